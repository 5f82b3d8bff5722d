# andi sweep plot: direct_zeta_bound over kappa and gamma from docs/figures/gain-scan.csv
if (!exists("png")) png = 'sweep.png'
set terminal pngcairo size 1000,750 font ',11' noenhanced
set output png
set title "direct_zeta_bound (docs/figures/gain-scan.csv)\nD: departed (|beta| > 10 deg or alpha > 60 deg), E: the run failed, blank: no finite value"
set xlabel "kappa"
set ylabel "gamma"
set cblabel "direct_zeta_bound"
set xtics ("0.01" 0, "0.1" 1, "0.3" 2, "1" 3, "3" 4, "10" 5, "100" 6, "1000" 7)
set ytics ("0.1" 0, "1" 1, "10" 2)
set xrange [-0.5:7.5]
set yrange [-0.5:2.5]
set palette rgbformulae 22,13,-31
set view map
$cells << EOD
0 0 81.90024426743854
0 1 25.90014634010539
0 2 8.193607890119297
1 0 80.26189669626412
1 1 25.38112832027082
1 2 8.026588470584914
2 0 80.23540789779985
2 1 25.372747746536657
2 2 8.54330013297541
3 0 80.22681877308634
3 1 25.370052574930387
3 2 13.427851764297685
4 0 80.22442538813769
4 1 25.369224332633237
4 2 8.276018116469187
5 0 80.22320977810793
5 1 25.368806410831223
5 2 8.022320977810795
6 0 80.22320977810793
6 1 25.368837478974154
6 2 8.022320977810795
7 0 80.22320977810793
7 1 25.368806410831223
7 2 8.022320977810795
EOD
$marks << EOD
0 0 ""
EOD
plot $cells using 1:2:3 with image notitle, $marks using 1:2:3 with labels font ',16' tc rgb 'black' notitle
