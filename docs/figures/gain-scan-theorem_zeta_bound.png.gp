# andi sweep plot: theorem_zeta_bound over kappa and gamma from docs/figures/gain-scan.csv
if (!exists("png")) png = 'sweep.png'
set terminal pngcairo size 1000,750 font ',11' noenhanced
set output png
set title "theorem_zeta_bound (docs/figures/gain-scan.csv)\nD: departed (|beta| > 10 deg or alpha > 60 deg), E: the run failed, blank: no finite value"
set xlabel "kappa"
set ylabel "gamma"
set cblabel "theorem_zeta_bound"
set xtics ("0.01" 0, "0.1" 1, "0.3" 2, "1" 3, "3" 4, "10" 5, "100" 6, "1000" 7)
set ytics ("0.1" 0, "1" 1, "10" 2)
set xrange [-0.5:7.5]
set yrange [-0.5:2.5]
set palette rgbformulae 22,13,-31
set view map
$cells << EOD
0 0 NaN
0 1 NaN
0 2 NaN
1 0 1240.015884997981
1 1 392.12745313830374
1 2 124.0015884997981
2 0 1279.9924455499224
2 1 404.7691515746811
2 2 127.99924455499226
3 0 1428.5698244668883
3 1 451.7534441902305
3 2 142.85698244668887
4 0 1754.7645921169528
4 1 554.9052868505919
4 2 175.4764592116953
5 0 NaN
5 1 789.6904801607496
5 2 249.72205638599794
6 0 NaN
6 1 1998.8799005699054
6 2 632.1013254931804
7 0 NaN
7 1 NaN
7 2 1860.0215384479518
EOD
$marks << EOD
0 0 ""
EOD
plot $cells using 1:2:3 with image notitle, $marks using 1:2:3 with labels font ',16' tc rgb 'black' notitle
