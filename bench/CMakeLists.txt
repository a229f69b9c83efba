# Benchmarks (Google Benchmark or bench executables printing figures).
