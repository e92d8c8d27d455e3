#!/usr/bin/env python3
"""Writes the fixtures block.inp (+ block_nodes.inp) and block.msh: one 2 x 2 x 2 block of
20 x 30 x 10 mm (in mm) in both formats, with the same sparse ids, sets and surfaces.

Node (i, j, k) is index i + 3 (j + 3 k) of fe::structured_block and has id 100 + 3 index;
element (i, j, k) has index i + 2 (j + 2 k) and id 10 (index + 1). The files list the nodes in
a shuffled order so the readers' dense indices differ from structured_block's.
Run from this directory: python3 make_block.py
"""
import random

xs, ys, zs = [0, 10, 20], [0, 15, 30], [0, 5, 10]
def nid(i, j, k): return 100 + 3 * (i + 3 * (j + 3 * k))
def eid(i, j, k): return 10 * (i + 2 * (j + 2 * k) + 1)
def corners(i, j, k):
    return [nid(i, j, k), nid(i + 1, j, k), nid(i + 1, j + 1, k), nid(i, j + 1, k),
            nid(i, j, k + 1), nid(i + 1, j, k + 1), nid(i + 1, j + 1, k + 1), nid(i, j + 1, k + 1)]

nodes = [(nid(i, j, k), xs[i], ys[j], zs[k]) for k in range(3) for j in range(3) for i in range(3)]
random.seed(14)
random.shuffle(nodes)
elements = [(eid(i, j, k), corners(i, j, k), k) for k in range(2) for j in range(2) for i in range(2)]

with open("block_nodes.inp", "w") as f:
    f.write("** the nodes of block.inp (mm), shuffled\n*NODE, NSET=ALL_NODES\n")
    for n in nodes:
        f.write(f"{n[0]}, {float(n[1])}, {n[2]:.6e}, {n[3]}.\n")

top = sorted(nid(i, j, 2) for j in range(3) for i in range(3))
xmax = sorted(nid(2, j, k) for k in range(3) for j in range(3))
with open("block.inp", "w") as f:
    f.write("** crushpad test fixture (make_block.py): a 2 x 2 x 2 block, 20 x 30 x 10 mm, in mm\n")
    f.write("*Heading\n block for test_mesh_io\n")
    f.write("*include, input = block_nodes.inp\n")
    f.write("*Element, type=c3d8r, ELSET = Bottom_Layer\n")
    for e, c, k in elements:
        if k != 0: continue
        if e == 20:  # one element continued on a second line
            f.write(f"{e}, {', '.join(map(str, c[:5]))},\n   {', '.join(map(str, c[5:]))}\n")
        else:
            f.write(f"{e}, {', '.join(map(str, c))}\n")
    f.write("** the top layer\n*ELEMENT, TYPE=C3D8\n")
    for e, c, k in elements:
        if k == 1: f.write(f"{e},{','.join(map(str, c))}\n")
    f.write("*ELSET, ELSET=TOP_LAYER, GENERATE\n50, 80, 10\n")
    f.write("*Elset, elset=Block\nbottom_layer, TOP_LAYER,\n")
    f.write("*NSET, NSET=BOTTOM, GENERATE\n100, 124, 3\n")
    f.write("*NSET, NSET=TOP\n" + ", ".join(map(str, top[:5])) + ",\n" + ", ".join(map(str, top[5:])) + "\n")
    f.write("*NSET,NSET=XMAX\n" + ", ".join(map(str, xmax)) + "\n")
    f.write("*SURFACE, NAME=TOP, TYPE=ELEMENT\nTOP_LAYER, S2\n")
    f.write("*Surface, name = Bottom\nBOTTOM_LAYER, s1\n")
    f.write("*SURFACE, NAME=XMAX\n20, S4\n40, S4\n60, S4\n80, S4\n")
    f.write("*SURFACE, NAME=TOP_NODES, TYPE=NODE\nTOP\n")
    f.write("*MATERIAL, NAME=FOAM\n*ELASTIC\n1.0, 0.3\n*DENSITY\n1e-9\n")
    f.write("*SOLID SECTION, ELSET=BLOCK, MATERIAL=FOAM\n*STEP\n*STATIC\n*END STEP\n")

# Gmsh: quadrangles of the faces, in alternating orientations (the reader orients them).
def quad(a, b, c, d, flip): return [a, d, c, b] if flip else [a, b, c, d]
top_q = [quad(nid(i, j, 2), nid(i + 1, j, 2), nid(i + 1, j + 1, 2), nid(i, j + 1, 2), (i + j) % 2)
         for j in range(2) for i in range(2)]
bottom_q = [quad(nid(i, j, 0), nid(i + 1, j, 0), nid(i + 1, j + 1, 0), nid(i, j + 1, 0), (i + j + 1) % 2)
            for j in range(2) for i in range(2)]
xmax_q = [quad(nid(2, j, k), nid(2, j + 1, k), nid(2, j + 1, k + 1), nid(2, j, k + 1), j % 2)
          for k in range(2) for j in range(2)]
ymin_q = [quad(nid(i, 0, k), nid(i + 1, 0, k), nid(i + 1, 0, k + 1), nid(i, 0, k + 1), 0)
          for k in range(2) for i in range(2)]
with open("block.msh", "w") as f:
    f.write("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n")
    f.write('$PhysicalNames\n6\n2 1 "TOP"\n2 2 "BOTTOM"\n2 3 "XMAX"\n3 4 "BOTTOM_LAYER"\n3 5 "TOP_LAYER"\n3 6 "BLOCK"\n$EndPhysicalNames\n')
    f.write("$Entities\n0 0 4 2\n")
    f.write("1 0 0 10 20 30 10 1 1 0\n2 0 0 0 20 30 0 1 2 0\n3 20 0 0 20 30 10 1 3 0\n4 0 0 0 20 0 10 0 0\n")
    f.write("1 0 0 0 20 30 5 2 4 6 0\n2 0 0 5 20 30 10 2 5 6 0\n$EndEntities\n")
    blocks = [nodes[:14], nodes[14:]]
    f.write(f"$Nodes\n2 27 100 178\n")
    for b, block in enumerate(blocks):
        f.write(f"3 {b + 1} 0 {len(block)}\n")
        for n in block: f.write(f"{n[0]}\n")
        for n in block: f.write(f"{n[1]} {n[2]} {n[3]}\n")
    f.write("$EndNodes\n")
    f.write("$Elements\n6 24 10 116\n")
    tag = 101
    for s, qs in enumerate([top_q, bottom_q, xmax_q, ymin_q]):
        f.write(f"2 {s + 1} 3 4\n")
        for q in qs:
            f.write(f"{tag} {' '.join(map(str, q))}\n")
            tag += 1
    for v in range(2):
        f.write(f"3 {v + 1} 5 4\n")
        for e, c, k in elements:
            if k == v: f.write(f"{e} {' '.join(map(str, c))}\n")
    f.write("$EndElements\n")
    f.write('$NodeData\n1\n"ignored view"\n1\n0.0\n3\n0\n1\n1\n100 0.5\n$EndNodeData\n')
