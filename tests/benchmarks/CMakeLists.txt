turmell_add_benchmark(kinematics_benchmarks SOURCES KinematicsBenchmark.cpp LIBS Turmell::core)
turmell_add_benchmark(analysis_benchmarks SOURCES AnalysisBenchmark.cpp LIBS Turmell::core)
turmell_add_benchmark(storage_benchmarks SOURCES StorageBenchmark.cpp LIBS Turmell::core)
turmell_add_benchmark(protocol_benchmarks SOURCES ProtocolBenchmark.cpp LIBS Turmell::core)
