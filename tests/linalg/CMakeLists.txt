target_sources(andi_tests PRIVATE test_lyapunov.cpp test_spectra.cpp)
