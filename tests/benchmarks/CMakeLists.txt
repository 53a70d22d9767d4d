turmell_add_benchmark(kinematics_benchmarks SOURCES KinematicsBenchmark.cpp LIBS Turmell::core)
