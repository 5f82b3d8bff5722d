target_sources(andi_lib PRIVATE lyapunov.cpp matrix_exponential.cpp spectra.cpp)
