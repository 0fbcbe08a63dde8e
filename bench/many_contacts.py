"""Writes CSV grasps of D contacts each (points around a circle, normals roughly inward, one
mu a grasp): the input for timing `forceclosure check --quality` on many contacts.

    python3 bench/many_contacts.py D ROWS > /tmp/dD.csv
"""
import math, random, sys
d = int(sys.argv[1]); rows = int(sys.argv[2]); random.seed(d)
hdr = ["id","mu"] + [f"{k}{i}{c}" for i in range(1,d+1) for k,c in [("p","x"),("p","y"),("n","x"),("n","y")]]
print(",".join(hdr))
for r in range(rows):
    vals = [f"g{r}", repr(random.uniform(0.1, 0.8))]
    for i in range(d):
        a = random.uniform(0, 2*math.pi); rad = random.uniform(0.5, 2.0)
        x, y = rad*math.cos(a), rad*math.sin(a)
        t = random.uniform(-0.5, 0.5)
        nx, ny = -math.cos(a+t), -math.sin(a+t)
        vals += [repr(x), repr(y), repr(nx), repr(ny)]
    print(",".join(vals))
