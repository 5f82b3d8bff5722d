andi_part(linalg SOURCES lyapunov.cpp matrix_exponential.cpp spectra.cpp PUBLIC core)
