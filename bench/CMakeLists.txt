# Benchmarks (bench apps printing figures).
