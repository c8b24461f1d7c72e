# Benchmarks: each prints a table. Targets for speed live here, never in timed unit tests.
