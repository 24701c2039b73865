"""Write the corrected JSBSim model copies in aircraft/models/ from the installed jsbsim package.

JSBSim's aircraft files are GPL: the copies keep their file headers and licence; each change is
marked in the file with a `cosim:` comment. Run `python scripts/patch_models.py` after a jsbsim
upgrade; `tests/test_models.py` checks the committed copies equal this script's output.

- f16: the stock flaperon summer adds the left and right flaperons, so aileron (which enters both
  with the same sign) acts as a symmetric flap (summer = -2 * aileron) and the trailing-edge flap
  (opposite signs) cancels. Negating the left input makes the summer 2 * flap, as intended. The
  gain after it (1.4324 = 1 / (2 * 0.349)) is the inverse of the one that turns 2 * flap-norm
  into radians (0.349 / 2); once the flap is no longer cancelled, the stock gain gives 2.9 rad of
  "flap" (8 times the lift of the real 20 deg) whenever the flaps deploy below 250 kt.
- 737: the model opens a telnet and a QTJSBSIM input socket (ports 5137, 5139) when loaded; the
  two <input> elements are removed so runs open no sockets and can run in parallel.
"""

from __future__ import annotations

import argparse
import shutil
import sys
from pathlib import Path

import jsbsim

ROOT = Path(__file__).resolve().parent.parent
OUT = ROOT / "aircraft" / "models"

F16_OLD = """   <summer name="fcs/flaperon-summer">
    <input>fcs/left-flaperon-norm</input>
    <input>fcs/right-flaperon-norm</input>
   </summer>

   <pure_gain name="fcs/flaperon-mix-rad">
    <input>fcs/flaperon-summer</input>
    <gain>1.4324</gain>"""
F16_NEW = """   <!-- cosim: left input negated: stock sum made aileron a symmetric flap -->
   <summer name="fcs/flaperon-summer">
    <input>-fcs/left-flaperon-norm</input>
    <input>fcs/right-flaperon-norm</input>
   </summer>

   <!-- cosim: the summer is 2 x flap-norm and full flap is 0.349 rad: gain 0.349/2, not
        its inverse 1/(2 x 0.349) = 1.4324, which gave 8x the flap lift below 250 kt -->
   <pure_gain name="fcs/flaperon-mix-rad">
    <input>fcs/flaperon-summer</input>
    <gain>0.1745</gain>"""

B737_OLD = """ <!-- this is the telnet interface -->
 <input port="5137" />

 <!-- 6 properties input, + 1 for the time stamp -->
 <input port="5139" type="QTJSBSIM" rate="20">
  <property> fcs/aileron-cmd-norm </property>
  <property> fcs/elevator-cmd-norm </property>
  <property> fcs/rudder-cmd-norm </property>
  <property> fcs/throttle-cmd-norm[0] </property>
  <property> fcs/throttle-cmd-norm[1] </property>
  <property> simulation/terminate </property>
 </input>
"""
B737_NEW = """ <!-- cosim: the telnet (5137) and QTJSBSIM (5139) input sockets are removed -->
"""

PATCHES = {"f16": [(F16_OLD, F16_NEW)], "737": [(B737_OLD, B737_NEW)]}


def patched(model: str) -> dict[str, str]:
    """The files of the patched model folder: relative path → text."""
    src = Path(jsbsim.get_default_root_dir()) / "aircraft" / model
    files = {}
    for p in sorted(src.rglob("*.xml")):
        files[str(p.relative_to(src))] = p.read_text()
    main = f"{model}.xml"
    for old, new in PATCHES[model]:
        if files[main].count(old) != 1:
            raise SystemExit(f"{src / main}: the text to patch was not found exactly once")
        files[main] = files[main].replace(old, new)
    return files


def main(argv: list[str] | None = None) -> int:
    argparse.ArgumentParser(description=__doc__.splitlines()[0]).parse_args(argv)
    for model in PATCHES:
        dst = OUT / model
        if dst.exists():
            shutil.rmtree(dst)
        for rel, text in patched(model).items():
            (dst / rel).parent.mkdir(parents=True, exist_ok=True)
            (dst / rel).write_text(text)
        print(f"wrote {dst}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
