# Benchmarks land with `make bench`.
