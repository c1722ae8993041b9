"""Transcribe the thesis's ANSYS 5.0A input decks (Appendix II) into CSV tables.

Run once by developers (the thesis text lives outside the repository; the
CSV outputs are committed)::

    .venv/bin/python tools/transcribe_decks.py [path/to/thesis.txt]

What it does
------------
1. Reads thesis lines 3495-4554 (the four decks SUBDISC, SUBPAD1, SUBPAD2,
   STABILITY).
2. Applies generic clean-ups (markdown fences and headings dropped, ``$``/``$$``
   LaTeX wrapping removed, ``\\*`` unescaped, trailing blanks stripped) and the
   explicit line-by-line fixes in :data:`FIXES` (OCR corrections, reconstructed
   elided parts, copying slips of the printed deck corrected from the deck's
   own pattern -- node 838, lines 3659 / 4008 -- and literal readings kept on
   purpose).  Every fix checks the raw
   thesis text it replaces, so a changed input fails loudly.
3. Interprets the subset of ANSYS commands used (N, NGEN, E, EGEN, EDELE,
   NUMSTR, TYPE, MAT, REAL, ET, MP, R, RMORE, CSYS, D, M, NROTAT, NSEL, SE,
   scalar/array parameters, ``*DIM``, ``*DO``/``*ENDDO``) with the semantics
   written down in ``data/transcription_note.md``.
4. Writes the tables under ``data/`` and ``data/transcription_fixes.csv``.

The output is deterministic: re-running on the same input rewrites identical
files.
"""

from __future__ import annotations

import csv
import math
import os
import re
import sys
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

#: The thesis OCR text is not part of the repository: pass its path, or set SQUEAL_THESIS_TEXT.
THESIS = Path(os.environ.get("SQUEAL_THESIS_TEXT", "thesis.txt"))
REPO = Path(__file__).resolve().parent.parent
DATA = REPO / "data"
FIRST, LAST = 3495, 4554

# --------------------------------------------------------------------------
# Thesis text locations used as provenance for reconstructions (OCR line no.)
# --------------------------------------------------------------------------
TXT_MU = 2524          # Ch 7.2 baseline: mu = 0.4, Ks = 24 MN/m
TXT_ABUT = 2926        # Ch 8.4 two nodes per ear, 2.4 MN/m per end
TXT_KA = 2881          # Ch 8.2 abutment stiffness 1.2 MN/m
TXT_KNODE = 2488       # Ch 6.4.5 nodal k = F_i / F_total * K_total; max node 109.5 N at 30 deg


@dataclass(frozen=True)
class Fix:
    """One line-level change: ``raw`` (thesis text, trailing blanks stripped) -> ``used``."""

    line: int
    raw: str
    used: tuple[str, ...]
    kind: str          # ocr | reconstruction | copying-slip | literal-kept | prose
    why: str
    alternative: str = ""


def _f(line, raw, used, kind, why, alternative=""):
    if isinstance(used, str):
        used = (used,)
    return Fix(line, raw, tuple(used), kind, why, alternative)


P2C = "OCR read comma(s) as period(s)"

# Pad node 838 (Appendix II lines 3659 and 4008): the pad outline is mirror-symmetric about
# its centre-line theta = 30 deg (node 1 at -7.33 / 1040 at 67.33 deg, 18 at 2 / 840 at 58 deg,
# ...).  838 is printed at 60 deg, but its mirror partner 16 (r 107.5 mm, 3 deg, line 3622)
# puts it at 57 deg; 60 deg is exactly the theta of node 848 printed two lines above it
# (3657 / 4006): a copying slip.  The other mirror defects (842, 1042, 1048; 1 deg, 0.5 mm,
# 1.33 deg) are kept as printed; data/pad_node_readings.csv records both variants.
SLIP_838 = ("copying slip: the pad outline is mirror-symmetric about theta = 30 deg and 838's mirror "
            "partner is node 16 (r 107.5 mm, 3 deg, line 3622), so 838 belongs at 60 - 3 = 57 deg; the "
            "printed 60 deg is the theta of node 848 on the neighbouring deck line (3657 / 4006). The "
            "largest of four mirror defects (842: 1 deg, 1042: 0.5 mm, 1048: 1.33 deg are kept as printed)")
SLIP_838_ALT = ("literal: theta = 60 deg for 838 and its copies (reading 'literal' of "
                "data/pad_node_readings.csv)")

# ---------------------------------------------------------------- SUBDISC
FIXES: list[Fix] = [
    _f(3498, "5.0A**", (), "prose", "continuation of the appendix heading, not a command"),
    _f(3541, "EGEN,59,1001,1005,1", "EGEN,59,100,1001,1005,1", "ocr",
       "node increment field lost: EGEN,ITIME,NINC,IEL1,IEL2,IEINC; copies of elements 1001-1005 "
       "must shift nodes by 100 (one 6 deg segment) to reach 25910..25920 as used at 3542-3549",
       "literal EGEN,59,1001,1005,1 would shift nodes by 1001 onto non-existent nodes"),
    _f(3542, "E,25910,25912,20012,20010", ("REAL,13", "E,25910,25912,20012,20010"), "reconstruction",
       "REAL,13 lost before the closing segment: the inner-ring element of every other segment has "
       "real 13 (8.3 mm) and the deck switches back with REAL,14 at 3543, which only makes sense "
       "if REAL,13 was active",
       "literal: element 1296 with real 14 (10.2 mm), breaking the axisymmetry of the disc"),
    _f(3547, "E.25914,25916,20016.20014", "E,25914,25916,20016,20014", "ocr", P2C),
    _f(3549, "E.25918.25920,20020.20018", "E,25918,25920,20020,20018", "ocr", P2C),
    _f(3552, "D.20010,UZ.0.,,25910,100,UX,UY", "D,20010,UZ,0,,25910,100,UX,UY", "ocr",
       P2C + "; D,NODE,Lab,VALUE,VALUE2,NEND,NINC,Lab2,Lab3"),
    _f(3553, "NSEL.ALL", "NSEL,ALL", "ocr", P2C),
    _f(3554, "NROTAT.ALL", "NROTAT,ALL", "ocr", P2C),
    _f(3560, "ANTYPE.SUBSTR", "ANTYPE,SUBSTR", "ocr", P2C),
    _f(3561, "SEOPT.SUBDISC,3", "SEOPT,SUBDISC,3", "ocr", P2C),
    _f(3564, "M.20012,UZ,25912,100", "M,20012,UZ,25912,100", "ocr", P2C),
    _f(3565, "M.20014,UZ,25914,100", "M,20014,UZ,25914,100", "ocr", P2C),
    _f(3566, "M.20016,UZ,25916,100", "M,20016,UZ,25916,100", "ocr", P2C),
    _f(3567, "M.20018,UZ,25918,100", "M,20018,UZ,25918,100", "ocr", P2C),
    _f(3573, "/EXIT.ALL", "/EXIT,ALL", "ocr", P2C),
    # ------------------------------------------------------------ SUBPAD1
    _f(3579, "/BATCH.LIST", "/BATCH,LIST", "ocr", P2C),
    _f(3580, "/FILNAM.SUBPAD1", "/FILNAM,SUBPAD1", "ocr", P2C),
    _f(3581, "/TITLE.SUBSTRUCTURING OF THE INBOARD PAD", "/TITLE,SUBSTRUCTURING OF THE INBOARD PAD",
       "ocr", P2C),
    _f(3587, "ET,3,14,,3", ("ET,3,14,,3", "ET,4,14,,3", "ET,6,45"), "reconstruction",
       "the deck uses TYPE,6 (bricks) and TYPE,4 (support springs) but defines only types 2 and 3; "
       "type 6 = STIF45 as in the STABILITY deck (4251); type 4 = COMBIN14 with KEYOPT(2)=3 "
       "(UZ-only spring), read from 'ET,2,4,14,,3' at 4249 and consistent with ground nodes offset in z only",
       "type 4 = COMBIN14 KEYOPT(2)=0 (3-D longitudinal spring): same stiffness for these z-aligned springs"),
    _f(3642, "NGEN.7,100,120,132,,,6,", "NGEN,7,100,120,132,,,6", "ocr", P2C),
    _f(3659, "N,838,107.5E-3,60", "N,838,107.5E-3,57", "copying-slip", SLIP_838, SLIP_838_ALT),
    _f(3701, "NGEN.2,200.1,1148,1,,4.75E-3", "NGEN,2,2000,1,1148,1,,,4.75E-3", "ocr",
       "INC must be 2000 (elements use 2001..3148) and the 4.75E-3 offset is DZ: a comma and a 0 "
       "were lost; backplate thickness 4.75 mm",
       "DY=4.75E-3 deg (literal field position) is meaningless"),
    _f(3705, "TYPE.6", "TYPE,6", "ocr", P2C),
    _f(3707, "MAT.2", "MAT,2", "ocr", P2C),
    _f(3711, "EGEN.4,1,1", "EGEN,4,1,1", "ocr", P2C),
    _f(3713, "E.1115,7,1116,1116,3115,2007,3116,3116", "E,1115,7,1116,1116,3115,2007,3116,3116", "ocr", P2C),
    _f(3715, "E.1116,7,8,1118,3116,2007,2008,3118", "E,1116,7,8,1118,3116,2007,2008,3118", "ocr", P2C),
    _f(3717, "E.1118,8,9,1119,3118,2008,2009,3119", "E,1118,8,9,1119,3118,2008,2009,3119", "ocr", P2C),
    _f(3719, "E.1115,1116,16,15,3115,3116,2016,2015", "E,1115,1116,16,15,3115,3116,2016,2015", "ocr", P2C),
    _f(3723, "E.1118,1119,19,18,3118,3119,2019,2018", "E,1118,1119,19,18,3118,3119,2019,2018", "ocr", P2C),
    _f(3739, "E.20,22,122,120,2020,2022,2122,2120", "E,20,22,122,120,2020,2022,2122,2120", "ocr", P2C),
    _f(3743, "EGEN.8,100,19,24,1", "EGEN,8,100,19,24,1", "ocr", P2C),
    _f(3749, "EGEN.4,2,68", "EGEN,4,2,68", "ocr", P2C),
    _f(3751, "E.822,834,844,820,2822,2834,2844,2820", "E,822,834,844,820,2822,2834,2844,2820", "ocr", P2C),
    _f(3753, "E.834,836,846,844,2834,2836,2846,2844", "E,834,836,846,844,2834,2836,2846,2844", "ocr", P2C),
    _f(3755, "EGEN.2,2,73", "EGEN,2,2,73", "ocr", P2C),
    _f(3763, "E.942,1148,1138,1138,2942,3148,3138,3138", "E,942,1148,1138,1138,2942,3148,3138,3138", "ocr", P2C),
    _f(3767, "E.944,1140,1142,946,2944,3140,3142,2946", "E,944,1140,1142,946,2944,3140,3142,2946", "ocr", P2C),
    _f(3769, "E.1040,940,942,1042,3040,2940,2942,3042", "E,1040,940,942,1042,3040,2940,2942,3042", "ocr", P2C),
    _f(3771, "EGEN.4,2,81", "EGEN,4,2,81", "ocr", P2C),
    _f(3779, "NGEN.2,2000,2011,2842,1,,,12.5E-3", "NGEN,2,2000,2011,2842,1,,,12.5E-3", "ocr", P2C),
    _f(3781, "NUMSTR.ELEM,101", "NUMSTR,ELEM,101", "ocr", P2C),
    _f(3787, "EGEN.3,2,102", "EGEN,3,2,102", "ocr", P2C),
    _f(3791, "EGEN.4,2,105", "EGEN,4,2,105", "ocr", P2C),
    _f(3793, "EGEN.8,100,105,108,1", "EGEN,8,100,105,108,1", "ocr", P2C),
    _f(3797, "NUMSTR.ELEM,150", "NUMSTR,ELEM,150", "ocr", P2C),
    _f(3801, "EGEN.3,2,150", "EGEN,3,2,150", "ocr", P2C),
    _f(3803, "NUMSTR.ELEM,201", "NUMSTR,ELEM,201", "ocr", P2C),
    _f(3809, "EGEN.8,100,202", "EGEN,8,100,202", "ocr", P2C),
    _f(3813, "NUMSTR.ELEM,301", "NUMSTR,ELEM,301", "ocr", P2C),
    _f(3817, "EGEN.8,100,301", "EGEN,8,100,301", "ocr", P2C),
    _f(3840, "MAT,2", "MAT,2", "literal-kept",
       "the comment at 3827 says the deleted backplate elements are replaced by friction material "
       "('peg'), but both pad decks (3840, 4158) print MAT,2; read literally the re-created "
       "elements 17/26/56/70 are steel again (only renumbered, 315-318)",
       "MAT,3: elements 315-318 (and 1315-1318) friction material"),
    _f(3852, "REAL,10", "REAL,4", "ocr",
       "real set 10 is never defined; the only set defined in the deck is R,4 'nodal support stiffness' "
       "(3597-3598) = 1.2E6 N/m, the stiffness the text gives per node (24 MN/m over 20 nodes, Ch 7.2)",
       "R,4 misprinted for R,10: same value"),
    _f(3864, "E,5432,432", ("E,5430,430", "E,5432,432"), "reconstruction",
       "support spring at node 430 lost: the piston ring pattern is symmetric (rows 24 and 36 deg "
       "carry r = 78, 80.5, 116.5, 118.5 mm nodes x20,x22,x30,x32; row 30 deg lacks only 430) and "
       "20 springs x 1.2 MN/m give the 24 MN/m backplate-piston stiffness of Ch 7.2",
       "literal: 19 springs, Ks = 22.8 MN/m"),
    _f(3893, "M,940,UY,1046,1,UX", "M,940,UY,1046,1,UX", "literal-kept",
       "range 940..1046 leaves the trailing-ear node 1048 without UX/UY masters while the leading ear "
       "(1..10) has all ten; kept literally",
       "M,940,UY,1048,1,UX"),
    _f(3899, "M,4022,UZ,4840,100,UY", "M,4022,UZ,4840,100,UY", "literal-kept",
       "NEND 4840 with step 100 selects the same nodes as 4822 (4022..4822); harmless"),
    _f(3900, "M,4024,UZ,4822,100,UY", "M,4024,UZ,4822,100,UY", "literal-kept",
       "NEND 4822 excludes friction-face node 4824 (row 54 deg, r 89.5 mm) from the masters although "
       "it is coupled to the disc; F(246) = 0 there so its interface element is null; kept literally",
       "M,4024,UZ,4824,100,UY"),
    _f(3915, "definition of the outboard pad and substructuring",
       "!definition of the outboard pad and substructuring", "prose", "comment without '!'"),
    # ------------------------------------------------------------ SUBPAD2
    _f(3930, "ET,3,14,,3", ("ET,3,14,,3", "ET,4,14,,3", "ET,6,45"), "reconstruction",
       "same as line 3587 (types 4 and 6 used but not defined)",
       "type 4 = COMBIN14 KEYOPT(2)=0"),
    _f(3947, "R,4,1,2E6", "R,4,1.2E6", "ocr", "period read as comma; same value as SUBPAD1 (3598)",
       "literal R,4,1,2E6 = K 1 N/m with damping 2E6"),
    _f(3991, "NGEN,7,100,10120,10132,,6,", "NGEN,7,100,10120,10132,,,6", "ocr",
       "one comma lost: the 6 deg step is DY (as in SUBPAD1 3642)", "literal DX = 6 m"),
]

# outboard pad node lines with '.ZZ' etc.: (line, raw, used)
_ZZ = [
    (3997, "N,10826.98.5E-3,54.ZZ", "N,10826,98.5E-3,54,ZZ"),
    (3998, "N,10828,107.5E-3,54.ZZ", "N,10828,107.5E-3,54,ZZ"),
    (3999, "N,10830,116.5E-3,54.ZZ", "N,10830,116.5E-3,54,ZZ"),
    (4000, "N,10832,118.5E-3,54.ZZ", "N,10832,118.5E-3,54,ZZ"),
    (4002, "N,10834.89.5E-3,55.5.ZZ", "N,10834,89.5E-3,55.5,ZZ"),
    (4003, "N,10844,89.5E-3,56.5.ZZ", "N,10844,89.5E-3,56.5,ZZ"),
    (4004, "N,10846.97.5E-3,58.5.ZZ", "N,10846,97.5E-3,58.5,ZZ"),
    (4005, "N,10836.97.5E-3,57.5.ZZ", "N,10836,97.5E-3,57.5,ZZ"),
    (4006, "N,10848,103.5E-3,60.ZZ", "N,10848,103.5E-3,60,ZZ"),
    (4009, "N,10840,116E-3,58.ZZ", "N,10840,116E-3,58,ZZ"),
    (4010, "N,10842,119E-3,57.5.ZZ", "N,10842,119E-3,57.5,ZZ"),
    (4012, "N,10940,104.5E-3,66.ZZ", "N,10940,104.5E-3,66,ZZ"),
    (4013, "N,10942,108.5E-3,63.5.ZZ", "N,10942,108.5E-3,63.5,ZZ"),
    (4014, "N,10944,116.5E-3,62.ZZ", "N,10944,116.5E-3,62,ZZ"),
    (4015, "N,10946,125E-3,60.ZZ", "N,10946,125E-3,60,ZZ"),
    (4016, "N,10948,128.5E-3,59.ZZ", "N,10948,128.5E-3,59,ZZ"),
    (4018, "N,10040,106.5E-3,67.33.ZZ", "N,11040,106.5E-3,67.33,ZZ"),
    (4019, "N,10042,112.5E-3,68.33.ZZ", "N,11042,112.5E-3,68.33,ZZ"),
    (4020, "N,10044,121E-3,66.ZZ", "N,11044,121E-3,66,ZZ"),
    (4021, "N,10046,128E-3,63.8.ZZ", "N,11046,128E-3,63.8,ZZ"),
    (4022, "N,10048,129.33E-3,59.ZZ", "N,11048,129.33E-3,59,ZZ"),
    (4024, "N,11115,107E-3,-1.8.ZZ", "N,11115,107E-3,-1.8,ZZ"),
    (4025, "N,11116,110E-3,-1.ZZ", "N,11116,110E-3,-1,ZZ"),
    (4026, "N,11118,117E-3,0.ZZ", "N,11118,117E-3,0,ZZ"),
    (4027, "N,11119,121E-3,1.5.ZZ", "N,11119,121E-3,1.5,ZZ"),
    (4029, "N,11138,110E-3,61.ZZ", "N,11138,110E-3,61,ZZ"),
    (4030, "N,11140,117E-3,60.ZZ", "N,11140,117E-3,60,ZZ"),
    (4031, "N,11142,121E-3,58.5.ZZ", "N,11142,121E-3,58.5,ZZ"),
    (4032, "N,11148,107E-3,61.8.ZZ", "N,11148,107E-3,61.8,ZZ"),
]
for _line, _raw, _used in _ZZ:
    _why = P2C
    _alt = ""
    if _raw.startswith("N,100") and _used.startswith("N,110"):
        _why = (P2C + "; node number 100xx -> 110xx (OCR or printed misprint): the trailing-ear nodes "
                "are 1040..1048 + 10000 = 11040..11048, which elements 1081-1084 (lines 4085-4086) and "
                "the masters of line 4217 use; as printed those nodes would be undefined")
        _alt = "literal node " + _raw[2:7] + " (elements 1081-1084 would reference undefined nodes)"
    FIXES.append(_f(_line, _raw, _used, "ocr", _why, _alt))

# 4008 carries both the OCR comma fix and the 838 copying slip (outboard copy of line 3659)
FIXES.append(_f(4008, "N,10838,107.5E-3,60.ZZ", "N,10838,107.5E-3,57,ZZ", "copying-slip",
                P2C + "; " + SLIP_838 + "; same slip in the outboard deck (inboard line 3659)",
                SLIP_838_ALT))

FIXES += [
    _f(4061, "E,10022,10012,10024,10024,12022,2012,12024,12024",
       "E,10022,10012,10024,10024,12022,12012,12024,12024", "ocr",
       "leading 1 of node 12012 lost (inboard counterpart 3731 uses 2012 = 12012 - 10000)"),
    _f(4093, "NUMSTR.ELEM,1101", "NUMSTR,ELEM,1101", "ocr", P2C),
    _f(4104, "NUMSTR.ELEM,1150", "NUMSTR,ELEM,1150", "ocr", P2C),
    _f(4158, "MAT,2", "MAT,2", "literal-kept", "as line 3840", "MAT,3"),
    _f(4174, "REAL,10", "REAL,4", "ocr", "as line 3852", ""),
    _f(4196, "E.15530,10530", "E,15530,10530", "ocr", P2C),
    _f(4198, "E.15330,10330", "E,15330,10330", "ocr", P2C),
    _f(4199, "E.15332,10332", "E,15332,10332", "ocr", P2C),
    _f(4215, "M.10001,UZ,11148,1", "M,10001,UZ,11148,1", "ocr", P2C),
    _f(4216, "M.10001,UY,10010,1,UX", "M,10001,UY,10010,1,UX", "ocr", P2C),
    _f(4217, "M.10940,UY,11046,1,UX", "M,10940,UY,11046,1,UX", "literal-kept",
       P2C + "; range leaves node 11048 without UX/UY masters, as 3893", "M,10940,UY,11048,1,UX"),
    _f(4219, "M.14012,UZ,14018,2,UY", "M,14012,UZ,14018,2,UY", "ocr", P2C),
    _f(4220, "M.14834,UZ,14840,2,UY", "M,14834,UZ,14840,2,UY", "ocr", P2C),
    _f(4221, "M.14022,UZ,14840,100,UY", "M,14022,UZ,14840,100,UY", "ocr", P2C),
    _f(4222, "M.14024,UZ,14822,100,UY", "M,14024,UZ,14822,100,UY", "literal-kept",
       P2C + "; NEND 14822 excludes 14824 as 3900 (F(346) = 0 there)", "M,14024,UZ,14824,100,UY"),
    _f(4223, "M.14026,UZ,14826,100,UY", "M,14026,UZ,14826,100,UY", "ocr", P2C),
    _f(4224, "M.14028,UZ,14828,100,UY", "M,14028,UZ,14828,100,UY", "ocr", P2C),
    _f(4225, "M.14030,UZ,14830,100,UY", "M,14030,UZ,14830,100,UY", "ocr", P2C),
    # ---------------------------------------------------------- STABILITY
    _f(4249, "ET,2,4,14,,3", ("ET,2,14,,1", "ET,3,14,,2", "ET,4,14,,3", "ET,5,27,,1,4"),
       "reconstruction",
       "literal reading (type 2 = element 4 with KEYOPTs 14, -, 3) is meaningless; read as the "
       "support-spring type 4 = COMBIN14 KEYOPT(2)=3 of the pad decks. Types 2/3 (COMBIN14 UX / UY "
       "springs for the abutments, comment 4534) and 5 (MATRIX27, used by TYPE,5 at 4512 and named at "
       "4450; unsymmetric KEYOPT(2)=1, stiffness KEYOPT(3)=4) are not printed and are reconstructed",
       "KEYOPTs of MATRIX27 not printed; ANSYS 5.0A numbering of keyopts assumed as in later releases"),
    _f(4263, "$R.3.1.2E6$", "R,3,1.2E6", "ocr",
       "LaTeX wrapping and periods for commas; comment 4261 gives KA = 1.2 MN/m"),
    _f(4271, "\\*DIM.F.,800", "*DIM,F,,800", "ocr", P2C + "; escaped asterisk"),
    _f(4273, "\\*DIM.K.,800", "*DIM,K,,800", "ocr", P2C + "; escaped asterisk"),
    _f(4275, "\\*DIM.MUK.,800", "*DIM,MUK,,800", "ocr", P2C + "; escaped asterisk"),
    _f(4359, "!continue to define as  $F(241) - F(253) = 0$",
       ("!continue to define as F(241) - F(253) = 0",) + tuple(f"F({i})=0" for i in range(241, 254)),
       "reconstruction", "elided assignments spelled out as the comment states (no effect: *DIM zero-fills)"),
    _f(4445, "\\*DO,I,1,53", ("MU=0.4", "*DO,I,1,53"), "reconstruction",
       f"MU is used (4448) but never defined in the printed deck; baseline friction coefficient "
       f"0.4 from Ch 7.2 (line {TXT_MU}) and Ch 8.2 (line {TXT_KA})"),
    _f(4447, "K(200+I)=KTOT(F(200+I)/FTOT)", "K(200+I)=KC*(F(200+I)/FTOT)", "ocr",
       f"KTOT is undefined and 'KTOT(...)' is not an ANSYS product; the nodal rule of Ch 6.4.5 "
       f"(line {TXT_KNODE}) is k_i = F_i/F_total x K_total with the total contact stiffness KC (4255-4257)",
       "KTOT a separate parameter equal to KC: same result"),
    _f(4458, "RMORE.", "RMORE,", "ocr", P2C),
    _f(4459, "RMORE.", "RMORE,", "ocr", P2C),
    _f(4467, "RMORE...K(200+I)", "RMORE,,,K(200+I)", "ocr", P2C),
    _f(4468, "RMORE.", "RMORE,", "ocr", P2C),
    _f(4469, "RMORE.", "RMORE,", "ocr", P2C),
    _f(4470, "RMORE.", "RMORE,", "ocr", P2C),
    _f(4471, "RMORE.", "RMORE,", "ocr", P2C),
    _f(4485, "-- reactionary forces", "!-- reactionary forces", "prose", "comment without '!'"),
    _f(4496, "SE.SUBDISC", "SE,SUBDISC", "ocr", P2C),
    _f(4497, "SE.SUBPAD1", "SE,SUBPAD1", "ocr", P2C),
    _f(4498, "SE.SUBPAD2", "SE,SUBPAD2", "ocr", P2C),
]

# ------------------------------------------------------------------------
# Reconstruction rules for the elided parts of the STABILITY deck
# ------------------------------------------------------------------------

def friction_face_order(offset: int) -> list[int]:
    """The 53 friction-face nodes of a pad in ascending node number.

    ``offset`` is 0 (inboard) or 10000 (outboard).  Base numbers: the leading
    edge 4012-4018 (step 2), the nine 6 deg rows 4022-4030 + 100 j (j = 0..8) and
    the trailing edge 4834-4840 (step 2).  F(200+i) / F(300+i) and real set
    200+i / 300+i belong to the i-th node of this list (rule R-IF).
    """
    base = [4012, 4014, 4016, 4018]
    for j in range(9):
        base += [4022 + 100 * j + 2 * m for m in range(5)]
    base += [4834, 4836, 4838, 4840]
    return [b + offset for b in base]


def disc_partner(pad_node: int) -> int:
    """Disc node coupled to a friction-face node (rule R-IF, see note).

    Logical-grid rule: the pad face is a grid of 11 angular rows (row 0 = leading
    edge nodes x012-x018, rows 1-9 = nodes at 6..54 deg, row 10 = trailing edge
    x834-x840) and radial slots taken inner to outer; row k couples to the disc
    nodes at theta = 6k deg, slots to the disc radial stations in order
    (78.5, 89.5, 98.5, 107.5, 120 mm; the 4-node edge rows start at 89.5 mm).
    """
    b = pad_node % 10000
    if b in (4012, 4014, 4016, 4018):
        return 20000 + (b - 4012) + 14
    if b in (4834, 4836, 4838, 4840):
        return 21000 + (b - 4834) + 14
    j, m = divmod(b - 4000, 100)
    if 0 <= j <= 8 and m in (22, 24, 26, 28, 30):
        return 20000 + 100 * (j + 1) + (m - 10)
    raise ValueError(f"node {pad_node} is not a friction-face node")


def _interface_lines(side_offset: int, real_base: int) -> tuple[str, ...]:
    """REAL/E commands for pairs 2..52 plus the REAL for pair 53 (elided by '.....')."""
    order = friction_face_order(side_offset)
    out = []
    for i, p in enumerate(order[1:-1], start=2):
        out += [f"REAL,{real_base + i}", f"E,{disc_partner(p)},{p}"]
    out.append(f"REAL,{real_base + 53}")
    return tuple(out)


# abutment nodes: two base-layer nodes at the circumferential end of each ear
# (the nodes with the most extreme theta; both carry UX/UY masters)
ABUTMENT_NODES = {"inboard": (1, 2, 1040, 1042), "outboard": (10001, 10002, 11040, 11042)}
ABUTMENT_GROUND = 7000      # ground node = pad node + 7000 (7001, 7002, 8040, 8042, 17001, ...)


def _abutment_lines(coords: dict[int, tuple[float, float, float]]) -> tuple[str, ...]:
    out = []
    nodes = ABUTMENT_NODES["inboard"] + ABUTMENT_NODES["outboard"]
    for n in nodes:
        r, t, z = coords[n]
        out.append(f"N,{n + ABUTMENT_GROUND},{r!r},{t!r},{z!r}")
    for typ in (2, 3):
        out += [f"TYPE,{typ}", "REAL,3"]
        out += [f"E,{n + ABUTMENT_GROUND},{n}" for n in nodes]
    out += [f"D,{n + ABUTMENT_GROUND},ALL,0" for n in nodes]
    return tuple(out)


def _outboard_loop(fixed_lines: dict[int, tuple[str, ...]]) -> tuple[str, ...]:
    """The inboard *DO block (4445-4478, as fixed) repeated for 300+I with MUK signs swapped."""
    body = []
    for ln in range(4445, 4479):
        for t in fixed_lines.get(ln, ()):
            if t.startswith("MU=") or t.startswith("!"):
                continue
            t = t.replace("200+I", "300+I")
            if t.startswith("RMORE") or t.startswith("R,"):
                t = t.replace("-MUK", "\0").replace("MUK", "-MUK").replace("\0", "MUK")
            body.append(t)
    return tuple(body)


# --------------------------------------------------------------------------
# Reading and cleaning
# --------------------------------------------------------------------------

def read_deck_lines(path: Path) -> dict[int, str]:
    lines = path.read_text(encoding="utf-8").split("\n")
    return {i: lines[i - 1].rstrip() for i in range(FIRST, LAST + 1)}


_LATEX = re.compile(r"^\$\$?(.*?)\$?\$$")


def generic_clean(text: str) -> tuple[str | None, str | None]:
    """Return (cleaned text or None if not deck content, name of generic rule applied)."""
    s = text.strip()
    if not s:
        return None, None
    if s.startswith("```") or s.startswith("#") or s.startswith("**"):
        return None, None
    rule = None
    m = _LATEX.match(s)
    if m and not s.startswith("!"):
        s, rule = m.group(1).strip(), "G-latex: $/$$ wrapping removed"
    if "\\*" in s:
        s = s.replace("\\*", "*")
        rule = (rule + "; " if rule else "") + "G-escape: \\* -> *"
    return s, rule


def build_statements(raw: dict[int, str]):
    """Apply generic rules and FIXES; return statements [(line, text, kind)] and the fix log."""
    by_line = {}
    for fx in FIXES:
        if fx.line in by_line:
            raise ValueError(f"two fixes for line {fx.line}")
        by_line[fx.line] = fx
    log = []
    fixed: dict[int, tuple[str, ...]] = {}
    kinds: dict[int, str] = {}
    for ln, text in raw.items():
        if ln in by_line:
            fx = by_line[ln]
            if text.strip() != fx.raw:
                raise ValueError(f"line {ln}: expected {fx.raw!r}, thesis has {text.strip()!r}")
            fixed[ln] = fx.used
            kinds[ln] = fx.kind
            log.append(dict(line=ln, raw=fx.raw, used=" | ".join(fx.used), kind=fx.kind,
                            why=fx.why, alternative=fx.alternative))
            continue
        s, rule = generic_clean(text)
        if s is None:
            continue
        fixed[ln] = (s,)
        kinds[ln] = "literal"
        if rule:
            log.append(dict(line=ln, raw=text.strip(), used=s, kind="generic", why=rule, alternative=""))
    return fixed, kinds, log


# --------------------------------------------------------------------------
# Interpreter
# --------------------------------------------------------------------------

DOF_ALL = ("UX", "UY", "UZ")


@dataclass
class Deck:
    name: str
    nodes: dict = field(default_factory=dict)      # n -> [r, theta, z, prov, recon]
    elems: dict = field(default_factory=dict)      # e -> dict
    et: dict = field(default_factory=dict)         # itype -> (ename, keyopts, prov, recon)
    mp: dict = field(default_factory=dict)         # (mat, prop) -> (value, prov)
    reals: dict = field(default_factory=dict)      # set -> {"values": [...], "prov": [...]}
    constraints: list = field(default_factory=list)
    masters: list = field(default_factory=list)
    nrotat: list = field(default_factory=list)
    deleted: list = field(default_factory=list)
    params: dict = field(default_factory=dict)
    arrays: dict = field(default_factory=dict)
    misc: list = field(default_factory=list)      # (command, args, line)
    warnings: list = field(default_factory=list)
    csys: int = 0
    type: int = 1
    mat: int = 1
    real: int = 1
    numstr: int = 1
    selection: set | None = None
    last_real: int | None = None
    imported: dict = field(default_factory=dict)  # SE name -> set of nodes


class Interpreter:
    def __init__(self):
        self.decks: dict[str, Deck] = {}
        self.deck: Deck | None = None

    # ---- expression evaluation -------------------------------------------
    def ev(self, s: str):
        s = s.strip()
        if s == "":
            return None
        d = self.deck
        expr = s
        for name in d.arrays:
            expr = re.sub(rf"\b{name}\(", f"{name}[", expr)
        # close brackets opened for arrays: replace the matching ')' of each 'NAME['
        out, stack = [], []
        i = 0
        while i < len(expr):
            c = expr[i]
            if c == "[":
                stack.append("]")
                out.append(c)
            elif c == "(":
                stack.append(")")
                out.append(c)
            elif c == ")":
                out.append(stack.pop())
            else:
                out.append(c)
            i += 1
        expr = "".join(out)
        if not re.fullmatch(r"[0-9A-Za-z_+\-*/().\[\] eE]*", expr):
            raise ValueError(f"unsupported expression {s!r}")
        ns = {k.upper(): v for k, v in d.params.items()}
        ns.update(d.arrays)
        # parameter names are case-insensitive in ANSYS
        expr_u = re.sub(r"\b([A-Za-z_]\w*)\b", lambda m: m.group(1).upper()
                        if not re.fullmatch(r"[0-9.]*[eE][-+]?\d*", m.group(1)) else m.group(1), expr)
        return eval(expr_u, {"__builtins__": {}}, ns)  # noqa: S307 - controlled input

    def num(self, s, default=0.0):
        v = self.ev(s) if s is not None else None
        return default if v is None else v

    # ---- element numbering -------------------------------------------------
    def next_elem(self):
        d = self.deck
        top = max(d.elems) + 1 if d.elems else 1
        return max(top, d.numstr)

    def add_elem(self, nodes, prov, recon, itype=None, mat=None, real=None):
        """Create an element with the next ANSYS number (MAX+1, at least the NUMSTR value).

        In the use pass (STABILITY) element nodes may be master nodes of the
        superelements read by SE; a node that is neither is recorded as a warning.
        """
        d = self.deck
        pool = set(d.nodes).union(*d.imported.values())
        missing = [n for n in nodes if n not in pool]
        if missing:
            if not d.imported:
                raise ValueError(f"{d.name} line {prov}: element nodes {missing} undefined")
            d.warnings.append((prov, f"element nodes {missing} are not master nodes of any superelement"))
        e = self.next_elem()
        d.elems[e] = dict(type=d.type if itype is None else itype, mat=d.mat if mat is None else mat,
                          real=d.real if real is None else real, nodes=tuple(nodes), prov=prov,
                          recon=recon)
        return e

    # ---- main loop ---------------------------------------------------------
    def run(self, statements):
        i = 0
        while i < len(statements):
            ln, text, recon = statements[i]
            up = text.upper()
            if up.startswith("*DO"):
                f = [x.strip() for x in text.split(",")]
                var, a, b = f[1], int(self.ev(f[2])), int(self.ev(f[3]))
                j = i + 1
                body = []
                while not statements[j][1].upper().startswith("*ENDDO"):
                    body.append(statements[j])
                    j += 1
                for k in range(a, b + 1):
                    self.deck.params[var.upper()] = k
                    self.run(body)
                i = j + 1
                continue
            self.command(ln, text, recon)
            i += 1

    def command(self, ln, text, recon):
        if text.startswith("!"):
            return
        f = [x.strip() for x in text.split(",")]
        cmd = f[0].upper()
        if cmd == "/FILNAM":
            self.deck = self.decks.setdefault(f[1].upper(), Deck(f[1].upper()))
            return
        if cmd.startswith("/") or self.deck is None:
            if self.deck is not None:
                self.deck.misc.append((cmd, f[1:], ln))
            return
        d = self.deck
        m = re.fullmatch(r"([A-Za-z_]\w*)(\((.+)\))?\s*=\s*(.+)", text)
        if m and "," not in text.split("=")[0]:
            name = m.group(1).upper()
            val = self.ev(m.group(4))
            if m.group(2):
                d.arrays[name][int(self.ev(m.group(3)))] = val
            else:
                d.params[name] = val
            return
        h = getattr(self, "c_" + cmd.lstrip("*").replace("/", ""), None)
        if h is None:
            d.misc.append((cmd, f[1:], ln))
            return
        h(f[1:] + [""] * 12, ln, recon)

    # ---- commands ----------------------------------------------------------
    def c_CSYS(self, a, ln, rc):
        self.deck.csys = int(self.num(a[0]))

    def c_ET(self, a, ln, rc):
        keyopts = tuple(int(self.num(x)) if x else 0 for x in a[2:8])
        self.deck.et[int(self.num(a[0]))] = (int(self.num(a[1])), keyopts, ln, rc)

    def c_MP(self, a, ln, rc):
        self.deck.mp[(int(self.num(a[1])), a[0].upper())] = (float(self.num(a[2])), ln)

    def c_R(self, a, ln, rc):
        nset = int(self.num(a[0]))
        vals = [self.ev(x) for x in a[1:7]]
        self.deck.reals[nset] = dict(values=[0.0 if v is None else float(v) for v in vals],
                                     prov=[ln], recon=rc)
        self.deck.last_real = nset

    def c_RMORE(self, a, ln, rc):
        d = self.deck
        vals = [self.ev(x) for x in a[0:6]]
        rs = d.reals[d.last_real]
        rs["values"] += [0.0 if v is None else float(v) for v in vals]
        rs["prov"].append(ln)

    def c_DIM(self, a, ln, rc):
        self.deck.arrays[a[0].upper()] = {i: 0.0 for i in range(1, int(self.num(a[2])) + 1)}

    def c_TYPE(self, a, ln, rc):
        self.deck.type = int(self.num(a[0]))

    def c_MAT(self, a, ln, rc):
        self.deck.mat = int(self.num(a[0]))

    def c_REAL(self, a, ln, rc):
        self.deck.real = int(self.num(a[0]))

    def c_NUMSTR(self, a, ln, rc):
        if a[0].upper() == "ELEM":
            self.deck.numstr = int(self.num(a[1]))

    def c_N(self, a, ln, rc):
        d = self.deck
        if d.csys != 1:
            raise ValueError(f"line {ln}: only CSYS,1 is used by the decks")
        n = int(self.num(a[0]))
        if n in d.nodes:
            raise ValueError(f"{d.name} line {ln}: node {n} defined twice")
        d.nodes[n] = [float(self.num(a[1])), float(self.num(a[2])), float(self.num(a[3])), str(ln), rc]

    def c_NGEN(self, a, ln, rc):
        d = self.deck
        itime, inc = int(self.num(a[0])), int(self.num(a[1]))
        n1 = int(self.num(a[2]))
        n2 = int(self.num(a[3], n1)) or n1
        ninc = int(self.num(a[4], 1)) or 1
        dx, dy, dz = (float(self.num(x)) for x in a[5:8])
        pattern = [n for n in range(n1, n2 + 1, ninc) if n in d.nodes]
        for k in range(1, itime):
            for n in pattern:
                r, t, z, prov, _ = d.nodes[n]
                new = n + k * inc
                if new in d.nodes:
                    raise ValueError(f"{d.name} line {ln}: NGEN would overwrite node {new}")
                d.nodes[new] = [r + k * dx, t + k * dy, z + k * dz, f"{ln} NGEN < {prov}", rc]

    def c_E(self, a, ln, rc):
        nodes = [int(self.num(x)) for x in a if x != ""]
        self.add_elem(nodes, str(ln), rc)

    def c_EGEN(self, a, ln, rc):
        d = self.deck
        itime, ninc = int(self.num(a[0])), int(self.num(a[1]))
        e1 = int(self.num(a[2]))
        e2 = int(self.num(a[3], e1)) or e1
        einc = int(self.num(a[4], 1)) or 1
        pattern = [e for e in range(e1, e2 + 1, einc) if e in d.elems]
        if not pattern:
            raise ValueError(f"{d.name} line {ln}: empty EGEN pattern")
        for k in range(1, itime):
            for e in pattern:
                src = d.elems[e]
                self.add_elem([n + k * ninc for n in src["nodes"]], f"{ln} EGEN < {src['prov']}", rc,
                              itype=src["type"], mat=src["mat"], real=src["real"])

    def c_EDELE(self, a, ln, rc):
        d = self.deck
        e = int(self.num(a[0]))
        old = d.elems.pop(e)
        d.deleted.append((e, old["nodes"], ln))

    def _nodes_range(self, a0, nend, ninc):
        d = self.deck
        if a0.upper() == "ALL":
            return sorted(d.selection if d.selection is not None else d.nodes)
        n1 = int(self.num(a0))
        n2 = int(self.num(nend, n1)) or n1
        step = int(self.num(ninc, 1)) or 1
        pool = set(d.nodes).union(*d.imported.values())
        return [n for n in range(n1, n2 + 1, step) if n in pool]

    def c_D(self, a, ln, rc):
        d = self.deck
        labs = [a[1]] + [x for x in a[6:11] if x]
        value = float(self.num(a[2]))
        for n in self._nodes_range(a[0], a[4], a[5]):
            for lab in labs:
                for dof in (DOF_ALL if lab.upper() == "ALL" else (lab.upper(),)):
                    d.constraints.append((n, dof, value, str(ln), rc))

    def c_M(self, a, ln, rc):
        d = self.deck
        labs = [a[1]] + [x for x in a[4:9] if x]
        for n in self._nodes_range(a[0], a[2], a[3]):
            for lab in labs:
                d.masters.append((n, lab.upper(), str(ln)))

    def c_NSEL(self, a, ln, rc):
        d = self.deck
        if a[0].upper() == "ALL":
            d.selection = None
        elif a[0].upper() == "NODE":
            lo, hi = int(self.num(a[1])), int(self.num(a[2]))
            d.selection = {n for n in d.nodes if lo <= n <= hi}
        else:
            raise ValueError(f"line {ln}: NSEL form not supported")

    def c_NROTAT(self, a, ln, rc):
        d = self.deck
        for n in self._nodes_range(a[0], a[1], a[2]):
            d.nrotat.append((n, d.csys, str(ln)))

    def c_SE(self, a, ln, rc):
        d = self.deck
        src = self.decks[a[0].upper()]
        master_nodes = {n for n, _, _ in src.masters}
        d.imported[src.name] = master_nodes
        e = self.next_elem()
        d.elems[e] = dict(type=d.type, mat=d.mat, real=d.real, nodes=(), se=src.name, prov=str(ln),
                          recon=rc)
        d.misc.append(("SE", [src.name], ln))


# --------------------------------------------------------------------------
# Geometry helpers (orientation of bricks)
# --------------------------------------------------------------------------
_HEX = np.array([[-1, -1, -1], [1, -1, -1], [1, 1, -1], [-1, 1, -1],
                 [-1, -1, 1], [1, -1, 1], [1, 1, 1], [-1, 1, 1]], float)


def xyz(r, t, z):
    return np.array([r * math.cos(math.radians(t)), r * math.sin(math.radians(t)), z])


def hex_detj(X):
    """det J of the trilinear map at the 2x2x2 Gauss points (X: 8x3)."""
    g = 1 / math.sqrt(3)
    out = []
    for p in _HEX * g:
        dN = np.array([[s[0] * (1 + s[1] * p[1]) * (1 + s[2] * p[2]),
                        s[1] * (1 + s[0] * p[0]) * (1 + s[2] * p[2]),
                        s[2] * (1 + s[0] * p[0]) * (1 + s[1] * p[1])] for s in _HEX]) / 8
        out.append(np.linalg.det(dN.T @ X))
    return np.array(out)


# --------------------------------------------------------------------------
# Table writers
# --------------------------------------------------------------------------

_OUT = [DATA]


def write_csv(name: str, header: list[str], rows: list[list], comments: list[str]):
    path = _OUT[0] / f"{name}.csv"
    with path.open("w", newline="", encoding="utf-8") as fh:
        for c in comments:
            if "\n" in c:
                raise ValueError("comment with newline")
            fh.write(f"# {c}\n")
        w = csv.writer(fh, lineterminator="\n")
        w.writerow(header)
        for r in rows:
            cells = []
            for v in r:
                if isinstance(v, float):
                    v = repr(round(float(v), 12)) if math.isfinite(v) else ""
                elif isinstance(v, bool):
                    v = "True" if v else "False"
                elif v is None:
                    v = ""
                v = str(v)
                if "#" in v:
                    raise ValueError(f"'#' in a cell of {name}: {v!r}")
                cells.append(v)
            w.writerow(cells)
    return path


COMMON = ("Source: thesis Appendix II (OCR text lines 3495-4554), transcribed by "
          "tools/transcribe_decks.py; fixes in transcription_fixes.csv; semantics in transcription_note.md.")


def main(path: Path = THESIS, out_dir: Path = DATA):
    """Transcribe the decks of ``path`` and write the tables into ``out_dir``; return the interpreter."""
    _OUT[0] = Path(out_dir)
    fixes_before = len(FIXES)
    raw = read_deck_lines(path)
    fixed, kinds, log = build_statements(raw)

    # coordinates needed for the abutment ground nodes: run the pad decks first
    def statements_for(fx):
        st = []
        for ln in sorted(fx):
            for t in fx[ln]:
                st.append((ln, t, kinds[ln] == "reconstruction" and t != raw[ln].strip()))
        return st

    # pass 1: decks without the STABILITY reconstructions needing pad coordinates
    interp0 = Interpreter()
    interp0.run([s for s in statements_for(fixed) if s[0] < 4238])
    coords = {}
    for name in ("SUBPAD1", "SUBPAD2"):
        for n, (r, t, z, *_r) in interp0.decks[name].nodes.items():
            coords[n] = (r, t, z)

    extra = [
        _f(4483, "!repeat the above command exactly but with opposite sign i.e. + becomes - for MUK",
           ("!repeat the above command exactly but with opposite sign i.e. + becomes - for MUK",)
           + _outboard_loop(fixed), "reconstruction",
           "the outboard *DO loop is elided; spelled out as the comment (4483-4485) says: the inboard "
           "loop with 300+I for 200+I and the sign of every MUK term reversed"),
        _f(4515, ".....", _interface_lines(0, 200), "reconstruction",
           "elided coupling list (inboard): rule R-IF (transcription_note.md) pairs the i-th friction-face "
           "node in ascending number with real set 200+i and the disc node of the same angular row and "
           "radial rank; the printed endpoints E,20014,4012 (REAL,201) and E,21020,4840 satisfy it"),
        _f(4528, ".....", _interface_lines(10000, 300), "reconstruction",
           "elided coupling list (outboard): rule R-IF with pad node + 10000 and real sets 300+i; "
           "endpoints E,20014,14012 (REAL,301) and E,21020,14840 satisfy it"),
        _f(4534, "!define ground nodes for the abutments and constraints use ux and uy dof springS",
           ("!define ground nodes for the abutments and constraints use ux and uy dof springs",)
           + _abutment_lines(coords), "reconstruction",
           f"elided abutment springs: two nodes at the end of each ear (Ch 8.4 line {TXT_ABUT}) to "
           f"fully fixed ground nodes (pad node + {ABUTMENT_GROUND}), one UX (type 2) and one UY "
           f"(type 3) COMBIN14 each, real 3 = KA = 1.2 MN/m per node (4261-4263, Ch 8.2 line {TXT_KA}); "
           f"nodes 1, 2 / 1040, 1042 (+10000 outboard) are the extreme-theta nodes of the ears and carry "
           f"UX/UY masters (3892-3893)",
           "any other pair of ear nodes among 1..10 / 940..1046 with UX,UY masters"),
    ]
    for fx in extra:
        if raw[fx.line].strip() != fx.raw:
            raise ValueError(f"line {fx.line}: expected {fx.raw!r}, thesis has {raw[fx.line].strip()!r}")
        fixed[fx.line] = fx.used
        kinds[fx.line] = fx.kind
        log = [r for r in log if r["line"] != fx.line]
        log.append(dict(line=fx.line, raw=raw[fx.line].strip(), used=" | ".join(fx.used), kind=fx.kind,
                        why=fx.why, alternative=fx.alternative))
    interp = Interpreter()
    statements = statements_for(fixed)
    interp.run(statements)
    write_all(interp, log, raw)
    del FIXES[fixes_before:]
    return interp


# --------------------------------------------------------------------------

def node_role(n):
    b = n % 10000
    if b < 2000:
        return "back_face"
    if b < 4000:
        return "backplate_top"
    if b < 5000:
        return "friction_face_layer"
    if b < 7000:
        return "support_ground"
    return "abutment_ground"


def write_all(interp: Interpreter, log: list[dict], raw: dict[int, str]):
    D = interp.decks
    disc, pin, pout, stab = D["SUBDISC"], D["SUBPAD1"], D["SUBPAD2"], D["STABILITY"]

    # ---------------------------------------------------------------- fixes
    log.sort(key=lambda r: r["line"])
    write_csv("transcription_fixes", ["line", "raw", "used", "kind", "why", "alternative"],
              [[r["line"], r["raw"], r["used"], r["kind"], r["why"], r["alternative"]] for r in log],
              ["Every change between the OCR thesis text (Appendix II, lines 3495-4554) and the ANSYS "
               "commands interpreted by tools/transcribe_decks.py.",
               "line: OCR line; raw: thesis text (trailing blanks stripped); used: command(s) "
               "interpreted, ' | ' separates several; kind: ocr | reconstruction | copying-slip | "
               "literal-kept | prose | generic.",
               "copying-slip rows correct a value the author mistyped in the printed deck (not an OCR "
               "error), shown by the deck's own pattern; 'alternative' gives the literal reading (node 838: "
               "mirror symmetry of the pad outline, variants in pad_node_readings.csv).",
               "Not listed (generic, no content change): blank lines, markdown code fences and headings "
               "(lines starting with ``` or a hash sign or **), trailing blanks.",
               "literal-kept rows record a doubtful reading deliberately left as printed; "
               "'alternative' gives the other reading."])

    # ---------------------------------------------------------------- disc
    rows = []
    for n in sorted(disc.nodes):
        r, t, z, prov, rc = disc.nodes[n]
        x, y, _ = xyz(r, t, z)
        rows.append([n, r, t, z, x, y, prov])
    write_csv("disc_nodes", ["node", "r_m", "theta_deg", "z_m", "x_m", "y_m", "provenance"], rows,
              ["Disc (SUBDISC deck) nodes, ANSYS numbers; cylindrical CSYS 1 as in the deck "
               "(r, theta in degrees, z), x = r cos(theta), y = r sin(theta).", COMMON,
               "provenance: thesis line of the creating command; 'L NGEN < M' = generated at line L "
               "from the node defined at line M."])
    rows = []
    for e in sorted(disc.elems):
        el = disc.elems[e]
        rows.append([e, disc.et[el["type"]][0], el["mat"], el["real"], *el["nodes"],
                     el["recon"] or "3542" in el["prov"] and el["real"] == 13, el["prov"]])
    write_csv("disc_elements", ["element", "ansys_type", "mat", "real", "n1", "n2", "n3", "n4",
                                "reconstructed", "provenance"], rows,
              ["Disc STIF63 shell elements (SUBDISC); node order I,J,K,L as in the deck.", COMMON,
               "reconstructed: element 1296 takes real 13 from the reconstructed REAL,13 before line 3542."])

    # ---------------------------------------------------------------- pads
    abut_ground = {n + ABUTMENT_GROUND: n for n in ABUTMENT_NODES["inboard"] + ABUTMENT_NODES["outboard"]}
    for side, deck, off in (("inboard", pin, 0), ("outboard", pout, 10000)):
        used = {n for e in deck.elems.values() for n in e["nodes"]}
        rows = []
        for n in sorted(deck.nodes):
            r, t, z, prov, rc = deck.nodes[n]
            x, y, _ = xyz(r, t, z)
            rows.append([n, r, t, z, x, y, node_role(n), n in used, deck.name, False, prov])
        for g, p in sorted(abut_ground.items()):
            if (p >= 10000) != (off == 10000):
                continue
            r, t, z, prov, rc = stab.nodes[g]
            x, y, _ = xyz(r, t, z)
            rows.append([g, r, t, z, x, y, "abutment_ground", True, "STABILITY", True, prov])
        write_csv(f"pad_{side}_nodes",
                  ["node", "r_m", "theta_deg", "z_m", "x_m", "y_m", "layer", "in_elements", "deck",
                   "reconstructed", "provenance"], rows,
                  [f"{side.capitalize()} pad ({deck.name}) nodes, ANSYS numbers, cylindrical CSYS 1 "
                   "(r, theta deg, z) plus x, y.", COMMON,
                   "layer: back_face (base layer, 1-1148 +offset), backplate_top (+2000), "
                   "friction_face_layer (+4000; only the 53 nodes in elements form the friction face), "
                   "support_ground (+5000, ground nodes of the piston/paw springs), "
                   "abutment_ground (reconstructed STABILITY ground nodes of the abutment springs).",
                   "in_elements: node is used by at least one element of its deck (NGEN also creates "
                   "unused nodes; they carry no stiffness and must be dropped before assembly)."])
        rows = []
        for e in sorted(deck.elems):
            el = deck.elems[e]
            if deck.et[el["type"]][0] != 45:
                continue
            X = np.array([xyz(*deck.nodes[n][:3]) for n in el["nodes"]])
            dj = hex_detj(X)
            if not (np.all(dj > 0) or np.all(dj < 0)):
                raise ValueError(f"{deck.name} element {e}: Jacobian changes sign")
            shape = {8: "hex", 6: "wedge"}[len(set(el["nodes"]))]
            rows.append([e, 45, el["mat"], el["real"], *el["nodes"], shape, int(np.sign(dj[0])),
                         el["recon"], el["prov"]])
        write_csv(f"pad_{side}_elements",
                  ["element", "ansys_type", "mat", "real", "n1", "n2", "n3", "n4", "n5", "n6", "n7",
                   "n8", "shape", "orientation", "reconstructed", "provenance"], rows,
                  [f"{side.capitalize()} pad STIF45 bricks ({deck.name}); node order I..P exactly as in "
                   "the deck; wedges are bricks with repeated nodes.", COMMON,
                   "real: active REAL pointer (ANSYS default 1; STIF45 takes no real constants).",
                   "orientation: sign of det J of the trilinear map with the deck node order (+1: IJKL "
                   "counter-clockwise seen from MNOP). Both signs occur; ANSYS accepts IJKL and MNOP "
                   "interchanged, an element routine must use |det J| or swap the faces.",
                   f"Deleted by EDELE (not listed): {', '.join(str(x[0]) for x in deck.deleted)}."])

    # ---------------------------------------------------------------- materials
    names = {1: "disc (grey cast iron)", 2: "pad backplate (mild steel)", 3: "pad friction material"}
    rows = []
    for deck in (disc, pin, pout):
        for mat in sorted({m for m, _ in deck.mp}):
            E, le = deck.mp[(mat, "EX")]
            rho, lr = deck.mp[(mat, "DENS")]
            nu = deck.mp.get((mat, "NUXY"), (math.nan, None))[0]
            rows.append([deck.name, mat, names[mat], E, rho, nu, 0.3, f"{le};{lr}"])
    write_csv("model_materials", ["deck", "mat", "component", "E_pa", "rho_kg_m3", "nu",
                                  "nu_ansys_default", "provenance"], rows,
              ["Material properties as the decks state them (MP commands).", COMMON,
               "nu is empty: no deck gives a Poisson ratio (no MP,NUXY), so ANSYS used its default 0.3 "
               "(nu_ansys_default). The text disagrees on several values: see transcription_note.md."])

    # ---------------------------------------------------------------- reals
    rows = []
    meaning = {("SUBDISC", 13): ("shell thickness (inner ring, 68-78.5 mm)", "m"),
               ("SUBDISC", 14): ("shell thickness (rubbing surface, 78.5-120 mm)", "m"),
               ("SUBPAD1", 4): ("support spring stiffness per node (piston)", "N/m"),
               ("SUBPAD2", 4): ("support spring stiffness per node (paw)", "N/m"),
               ("STABILITY", 3): ("abutment spring stiffness KA per node and direction", "N/m")}
    for deck in (disc, pin, pout, stab):
        for rs in sorted(deck.reals):
            v = deck.reals[rs]
            prov = ";".join(str(p) for p in v["prov"][:1]) if rs < 200 else "4445-4478" if rs < 300 else "4483 recon"
            if (deck.name, rs) in meaning:
                what, unit = meaning[(deck.name, rs)]
                rows.append([deck.name, rs, what, v["values"][0], unit, "", False, prov])
            else:
                kval = stab.arrays["K"][rs]
                rows.append([deck.name, rs, "MATRIX27 interface normal stiffness k_i = KC*F_i/FTOT",
                             kval, "N/m", "KC*F(%d)/FTOT" % rs, rs >= 300, prov])
                rows.append([deck.name, rs, "MATRIX27 interface friction term mu*k_i",
                             stab.arrays["MUK"][rs], "N/m", "MU*K(%d)" % rs, True, prov])
    write_csv("model_real_constants", ["deck", "real", "meaning", "value", "unit", "expression",
                                       "reconstructed", "provenance"], rows,
              ["Real constant sets of the decks (R/RMORE).", COMMON,
               "MATRIX27 sets 201-253 (inboard) and 301-353 (outboard) are evaluated at the deck's KC = "
               "350 MN/m, FTOT = 1734.9 N and the reconstructed MU = 0.4; each set is one 12x12 matrix "
               "whose printed RMORE layout is discussed in transcription_note.md (the elements helper "
               "builds it from eqs 3.17/3.18).",
               "reconstructed: the inboard loop (sets 201-253) is printed, the outboard loop (301-353) is "
               "reconstructed; every mu*k row depends on the reconstructed MU = 0.4."])

    # ---------------------------------------------------------------- springs
    rows = []
    dofname = {0: "axial (3-D longitudinal)", 1: "UX", 2: "UY", 3: "UZ"}
    for deck, role in ((pin, "support (piston)"), (pout, "support (paw)"), (stab, "abutment")):
        for e in sorted(deck.elems):
            el = deck.elems[e]
            etype = deck.et.get(el["type"])
            if etype is None or etype[0] != 14:
                continue
            ni, nj = el["nodes"]
            ground = ni if node_role(ni) in ("support_ground", "abutment_ground") else nj
            padn = nj if ground == ni else ni
            k = deck.reals[el["real"]]["values"][0]
            recon = bool(el["recon"]) or deck.name == "STABILITY"
            rows.append([deck.name, e, role, 14, etype[1][1], dofname[etype[1][1]], el["real"], ni, nj,
                         padn, ground, k, recon, el["prov"]])
    write_csv("model_springs", ["deck", "element", "role", "ansys_type", "keyopt2", "dof", "real",
                                "node_i", "node_j", "pad_node", "ground_node", "stiffness_n_per_m",
                                "reconstructed", "provenance"], rows,
              ["Every COMBIN14 spring of the decks: support springs of the pad decks (to ground nodes "
               "pad node + 5000, fully fixed) and the reconstructed abutment springs of STABILITY.", COMMON,
               "dof: the nodal DOF the spring acts on (COMBIN14 KEYOPT(2)); pad nodes are not rotated, "
               "so UX/UY are global Cartesian, UZ is axial.",
               "stiffness_n_per_m: per spring. Support: SUBPAD1 20 x 1.2 MN/m = 24 MN/m; SUBPAD2 30 x "
               "1.2 MN/m = 36 MN/m (text: 24 MN/m for both). Abutment: 2 nodes x 2 DOF x 1.2 MN/m per ear.",
               "reconstructed: spring 415 (node 430, lost line before 3864) and all abutment springs."])

    # ---------------------------------------------------------------- constraints, nrotat, masters
    rows = []
    for deck in (disc, pin, pout, stab):
        used = {n for e in deck.elems.values() for n in e["nodes"]}
        for n, dof, val, prov, rc in deck.constraints:
            rows.append([deck.name, n, dof, val, n in used, bool(rc) or deck.name == "STABILITY", prov])
    write_csv("model_constraints", ["deck", "node", "dof", "value_m", "in_elements", "reconstructed",
                                    "provenance"], rows,
              ["D commands expanded (one row per node and DOF; ALL = UX, UY, UZ).", COMMON,
               "SUBDISC: inner periphery (r = 68 mm) UZ, UX, UY fixed, rotations free. Pads: every "
               "existing node in the NSEL range (ground nodes) fully fixed, most of them unused.",
               "STABILITY rows are the reconstructed abutment ground nodes."])
    rows = []
    for deck in (disc, pin, pout, stab):
        for n, cs, prov in deck.nrotat:
            rows.append([deck.name, n, cs, prov])
    write_csv("model_nrotat", ["deck", "node", "csys", "provenance"], rows,
              ["Nodes whose nodal coordinate system NROTAT rotates into the active system (CSYS 1, "
               "cylindrical: UX radial, UY tangential, UZ axial). All other nodes keep global Cartesian "
               "nodal axes.", COMMON,
               "SUBDISC: NSEL,ALL then NROTAT,ALL -> all 360 disc nodes. SUBPAD1/2: NROTAT,ALL while "
               "only the ground nodes 5001-5700 / 15001-15900 are selected -> only those (fully fixed, "
               "so without effect); the pad nodes, including the friction face, stay Cartesian. "
               "STABILITY: no NROTAT."])
    rows = []
    for deck in (disc, pin, pout):
        used = {n for e in deck.elems.values() for n in e["nodes"]}
        for n, dof, prov in deck.masters:
            rows.append([deck.name, n, dof, n in used, prov])
    write_csv("model_master_dofs", ["deck", "node", "dof", "in_elements", "provenance"], rows,
              ["Master DOFs (M commands expanded over existing nodes) of the three substructures.", COMMON,
               "in_elements False: master on a node no element uses (1115, 1148 and their outboard "
               "copies after EDELE 5, 8, 75, 78); such DOFs have no stiffness or mass."])

    # ---------------------------------------------------------------- forces and pairs
    F = stab.arrays["F"]
    rows = []
    for side, base, off in (("inboard", 200, 0), ("outboard", 300, 10000)):
        for i, p in enumerate(friction_face_order(off), start=1):
            idx = base + i
            if base == 200 and idx <= 240 or base == 300:
                prov = str(_fline(raw, idx))
                stated = "assignment"
            else:
                prov, stated = "4359", "comment F(241)-F(253)=0"
            rows.append([side, idx, F[idx], p, disc_partner(p), stated, i != 1, prov])
    write_csv("pad_nodal_forces", ["side", "f_index", "force_n", "pad_node", "disc_node", "stated_by",
                                   "mapping_reconstructed", "provenance"], rows,
              ["Nodal contact reaction forces F(201..253) (inboard, piston) and F(301..353) (outboard, "
               "paw) of the STABILITY deck (Ch 5 contact analysis, mu = 0.4, 10 bar).", COMMON,
               "pad_node: rule R-IF, index 200+i / 300+i -> i-th friction-face node in ascending number "
               "(4012 ... 4840); fixed by the printed REAL,201 / E,20014,4012 pair.",
               "Sums: inboard 1727.028 N, outboard 1735.10221 N; FTOT = 1734.9 N (line 4259)."])
    rows = []
    for e in sorted(stab.elems):
        el = stab.elems[e]
        if el["type"] != 5:
            continue
        dn, pn = el["nodes"]
        side = "inboard" if pn < 10000 else "outboard"
        src = pin if side == "inboard" else pout
        pr, pt, pz = src.nodes[pn][:3]
        dr, dt, dz = disc.nodes[dn][:3]
        dxy = float(np.linalg.norm(xyz(pr, pt, 0)[:2] - xyz(dr, dt, 0)[:2]))
        pm = {(n, d) for n, d, _ in src.masters}
        dmm = {(n, d) for n, d, _ in disc.masters}
        printed = el["prov"] in ("4514", "4516", "4527", "4529")
        rows.append([side, e, el["real"], dn, pn, dr, dt, pr, pt, dxy, (pn, "UZ") in pm, (pn, "UY") in pm,
                     (dn, "UZ") in dmm, (dn, "UY") in dmm, not printed, el["prov"]])
    write_csv("interface_pairs", ["side", "element", "real", "disc_node", "pad_node", "disc_r_m",
                                  "disc_theta_deg", "pad_r_m", "pad_theta_deg", "offset_xy_m",
                                  "pad_uz_master", "pad_uy_master", "disc_uz_master", "disc_uy_master",
                                  "reconstructed", "provenance"], rows,
              ["MATRIX27 interface elements of the STABILITY deck (TYPE 5): E,disc node,pad node with "
               "real set 200+i (inboard) / 300+i (outboard).", COMMON,
               "Only the four endpoint elements are printed (4514, 4516, 4527, 4529); the rest follow "
               "rule R-IF. element: number ANSYS assigns (superelements take 1-3).",
               "offset_xy_m: in-plane distance between the paired nodes. *_master: whether the DOF is a "
               "master of its substructure (disc masters are UZ only; 4824 and 14824 have none)."])

    # ---------------------------------------------------------------- stability parameters
    P = stab.params
    rows = [
        ["KC", P["KC"], "", "N/m", "total interface contact stiffness of the run printed", False, "4255;4257"],
        ["FTOT", P["FTOT"], "", "N", "total applied force used to normalise F(i)", False, "4255;4259"],
        ["KA", stab.reals[3]["values"][0], "", "N/m", "abutment stiffness per node and direction (R,3)",
         False, "4261;4263"],
        ["MU", P["MU"], "", "1", "friction coefficient (not printed; Ch 7.2 baseline)", True, f"{TXT_MU}"],
        ["ANTYPE", math.nan, "MODAL", "", "analysis type", False, "4548"],
        ["MODOPT_method", math.nan, "DAMP", "", "eigensolver (damped / unsymmetric)", False, "4549"],
        ["MODOPT_nmodes", 100.0, "", "1", "number of modes requested", False, "4549"],
        ["MODOPT_f_start", 2000.0, "", "Hz", "lower end of the frequency band", False, "4549"],
        ["MODOPT_f_end", 11000.0, "", "Hz", "upper end of the frequency band", False, "4549"],
        ["sum_F_inboard", sum(F[i] for i in range(201, 254)), "", "N", "sum of F(201..253)", False, "4279-4359"],
        ["sum_F_outboard", sum(F[i] for i in range(301, 354)), "", "N", "sum of F(301..353)", False, "4363-4443"],
    ]
    for t in sorted(stab.et):
        ename, kop, ln, rc = stab.et[t]
        desc = {63: "STIF63 elastic shell", 14: "COMBIN14 spring", 27: "MATRIX27 stiffness matrix",
                45: "STIF45 brick", 50: "MATRIX50 superelement"}[ename]
        use = {1: "disc shell (inside SUBDISC)", 2: "abutment springs, UX", 3: "abutment springs, UY",
               4: "support springs, UZ (inside SUBPAD1/2)", 5: "pad-disc interface elements",
               6: "pad bricks (inside SUBPAD1/2)", 7: "superelements SUBDISC, SUBPAD1, SUBPAD2"}[t]
        kstr = " ".join(f"K{i + 1}={k}" for i, k in enumerate(kop) if k)
        rows.append([f"ET{t}", float(ename), kstr, "", f"{desc}; {use}", bool(rc) or t in (2, 3, 5), str(ln)])
    write_csv("stability_deck_parameters", ["parameter", "value", "value_text", "unit", "description",
                                            "reconstructed", "provenance"], rows,
              ["Parameters of the coupled STABILITY deck (lines 4239-4553).", COMMON,
               "ETn rows: element type n, value = ANSYS element number, value_text = non-zero KEYOPTs."])


def _fline(raw: dict[int, str], idx: int) -> int:
    for ln, t in raw.items():
        if re.search(rf"F\({idx}\)=", t):
            return ln
    raise ValueError(f"F({idx}) not found")


if __name__ == "__main__":
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else THESIS)
