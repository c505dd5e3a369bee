"""Encoder throughput for 20 robots (DESIGN section 7); same as ``lognav bench sensing``.

Usage: python benchmarks/bench_sensing.py [--json] [--robots N] [--repeats R]
"""

import argparse

from lognav.sensing import bench

if __name__ == "__main__":
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--json", action="store_true", help="print the figures as JSON")
    p.add_argument("--robots", type=int, default=20)
    p.add_argument("--repeats", type=int, default=200)
    a = p.parse_args()
    bench.run(n_robots=a.robots, repeats=a.repeats, as_json=a.json)
