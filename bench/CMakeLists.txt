# SPDX-License-Identifier: MIT
# Benchmarks: run by `make bench` (bench/run), never by the tests.
