"""Are two runs' logs equal? Compares every non-timing field of two log.csv files row by row (session 32).

python compare_logs.py RUN_A/log.csv RUN_B/log.csv
"""

import csv
import sys

from lognav.train.trainer import TIMING_FIELDS

with open(sys.argv[1], newline="") as f:
    a = list(csv.DictReader(f))
with open(sys.argv[2], newline="") as f:
    b = list(csv.DictReader(f))
keys = [k for k in a[0] if k not in TIMING_FIELDS and k in b[0]]
n = min(len(a), len(b))
diff = [(i + 1, k, a[i][k], b[i][k]) for i in range(n) for k in keys if a[i][k] != b[i][k]]
print(
    f"{n} common rows ({len(a)} / {len(b)}), {len(keys)} non-timing fields, {len(diff)} differing cells",
    diff[:3],
)
