# Benchmarks (Google Benchmark), apart from the tests: never run by ctest.
bipednav_add_subdirectories()
