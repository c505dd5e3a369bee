"""lognav.eval: episode runner, metrics (Ar, Aav, Atd, ...), reports, Table II reproduction, figures, GIFs.

Modules: `controllers` (what drives the robots), `runner` (seeded episodes), `metrics`, `report`
(`lognav eval`), `reproduce` (`lognav reproduce`), `paper` (Table II data), `render` / `animate`
(figures, GIFs), `commands` (the argparse subcommands).
"""
