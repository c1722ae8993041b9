"""Print the decision-bearing text of the book's checked tables (run by test_blas_states.py).

Episodes and letters of the Ch 7 sweeps, Table 7.1 and the §7.3.2 table, and the
convergence families of levels L0 and L1 (the knife edge of the old tracker).
"""

import pandas as pd

from squeal.chapters.beyond import convergence as cv
from squeal.chapters.ch7 import tables as st
from squeal.thesis import coupled_analysis as ca

pd.set_option("display.width", 250)
COLS = ["p_first", "p_last", "n_points", "f_at_max_hz", "max_sigma_ansys", "ambiguous_start", "ambiguous_end"]

for ks in (24.0, 2.4, 240.0):
    ep = st.thesis_episodes(ks)
    print(ks, {m: (None if e is None else int(e["episode"])) for m, e in st.mode_matches(ks).items()})
    print(ep.rename(columns={"kc_first": "p_first", "kc_last": "p_last"})[COLS]
          .round({"f_at_max_hz": 0, "max_sigma_ansys": 1}).to_string())
print(st.table_7_1())
print(st.support_table())
for level in ((1, 1), (2, 1)):
    m = cv.level_model(level, 24.0)
    sw = ca.sweep_kc(model=m)
    print(cv.families_of(m, sw, level, 24.0).drop(columns=["seconds"])
          .round({"f_at_max_hz": 0, "f_mid_hz": 0, "max_sigma_ansys": 1}).to_string())
