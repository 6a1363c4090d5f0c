"""Programs the benchmark runs in fresh interpreters (``python -m benchmarks.programs.NAME``).

Each prints one line of JSON as its last line of output.
"""
