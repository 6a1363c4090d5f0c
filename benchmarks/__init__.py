"""The benchmark suite of pkmflex (``python -m benchmarks.run``, ``make bench``).

- :mod:`benchmarks.run`        entry point: arguments and the order of the measurements
- :mod:`benchmarks.harness`    inputs, timed cases in interleaved rounds, threads, machine
- :mod:`benchmarks.baselines`  the single-pass-CSE and ``sympy.lambdify`` baselines
- :mod:`benchmarks.analysis`   accuracy comparison and the hot loop's instruction mix
- :mod:`benchmarks.processes`  measurements in fresh interpreters (start-up, generation, memory)
- :mod:`benchmarks.programs`   the programs those interpreters run
- :mod:`benchmarks.render`     the tables of ``benchmarks/RESULTS.md``

Run from the repository root, where ``derive`` and ``benchmarks`` are importable.
"""
