#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# tests/unit/solid_fe/meshes/make_meshes.py - regenerate the test meshes (needs Debian's gmsh):
# the meshes of the .geo files, ASCII and binary, and the refusal fixtures derived from
# plate_ascii.msh / plate_bin.msh. Each fixture opens with a $Comments section (a section Gmsh
# and our reader skip) saying what it tests: "expect: <text of the error message>".
import subprocess, sys, os
os.chdir(os.path.dirname(os.path.abspath(__file__)))
def gmsh(geo, out, binary=False):
    cmd = ["gmsh", "-2", geo, "-format", "msh41", "-o", out] + (["-bin"] if binary else [])
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
gmsh("plate.geo", "plate_ascii.msh")
gmsh("plate.geo", "plate_bin.msh", True)
gmsh("square_tri.geo", "square_tri.msh")

def with_comment(lines, text):
    # after $EndMeshFormat (line 3)
    return lines[:3] + ["$Comments\n", "expect: " + text + "\n", "$EndComments\n"] + lines[3:]

src = open("plate_ascii.msh").readlines()
def fixture(name, edit, expect):
    lines = with_comment(list(src), expect)
    lines = edit(lines)
    open(name, "w").writelines(lines)
    return lines
def replace_line(old, new):
    def f(lines):
        k = lines.index(old)
        lines[k] = new
        return lines
    return f
# element 8 numbered clockwise (5 13 14 6 instead of 5 6 14 13)
fixture("inverted.msh", replace_line("8 5 6 14 13 \n", "8 5 13 14 6 \n"),
        "inverted.msh:LINE: element 8 (quadrangle) is inverted")
# the quadrangle block declared as 8-node hexahedra (type 5)
fixture("hex.msh", replace_line("2 1 3 8\n", "2 1 5 8\n"),
        "hex.msh:LINE: element type 5 refused (8-node hexahedron")
# the quadrangle block declared as 6-node triangles (type 9, second order)
fixture("unknown_type.msh", replace_line("2 1 3 8\n", "2 1 9 8\n"),
        "unknown_type.msh:LINE: element type 9 refused")
# cut in the middle of $Nodes (after the node tags of the curve 1 block)
def cut_nodes(lines):
    k = lines.index("0.3232584472467723 0 0\n")
    return lines[:k]
fixture("truncated.msh", cut_nodes, "truncated.msh:LINE: truncated file: unexpected end in $Nodes")
# binary: the file cut 40 bytes into $Elements
b = open("plate_bin.msh", "rb").read()
k = b.index(b"$Elements") + len(b"$Elements\n") + 40
open("truncated_bin.msh", "wb").write(b[:k])
# fill in the line numbers of the messages (the line the reader stops at)
for name, key in (("inverted.msh", "8 5 13 14 6 \n"), ("hex.msh", "2 1 5 8\n"),
                  ("unknown_type.msh", "2 1 9 8\n")):
    lines = open(name).readlines()
    line = lines.index(key) + 1
    lines[4] = lines[4].replace("LINE", str(line))
    open(name, "w").writelines(lines)
lines = open("truncated.msh").readlines()
lines[4] = lines[4].replace("LINE", str(len(lines)))  # the last line
open("truncated.msh", "w").writelines(lines)
