"""The ``pkmflex`` command: reproduce the paper's Section 4, simulate one machine, parameters.

    pkmflex reproduce [--out DIR]      Figs. 1-8, their CSVs and summary.md / summary.csv
    pkmflex simulate [options]         one machine along a planned or given trajectory
    pkmflex animate --out FILE.gif     the machine moving along the path (GIF; MP4 with ffmpeg)
    pkmflex workspace [options]        maps of one machine over a grid of poses (heatmaps, data)
    pkmflex sweep [options]            many designs x cases along a path, as a Parquet table
    pkmflex check-params [--params F]  consistency findings of a parameter set
    pkmflex params [--template]        a parameter set (or a commented template) as TOML
    pkmflex warm-up                    compile every kernel into Numba's cache, ahead of use

A user error (bad argument, invalid pose, missing file) prints one line
``pkmflex: error: ...`` to stderr and exits with status 2.

One module per group of subcommands, each with its ``cmd_*`` functions and an ``add_*``
that registers a subcommand's parser: :mod:`.paper` (reproduce, check-params),
:mod:`.simulate` (simulate, animate), :mod:`.workspace`, :mod:`.sweep`, :mod:`.params`,
:mod:`.warmup`; what they share (the parser class, argument types, common options, the
parameter loader) in :mod:`.shared`; :mod:`.app` assembles the parser and runs it.
"""

from .app import build_parser, main

__all__ = ["build_parser", "main"]
