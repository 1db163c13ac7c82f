#!/usr/bin/python3
# SPDX-License-Identifier: MIT
# Writes ring.edg.xml: two half-circle edges whose shapes are the middle of
# the carriageway on the circle of radius 637 m around (0,0) (report §3.1,
# D1). One shape point per degree: the chord sag is 637 (1 - cos 0.5°) =
# 2.4 cm, far below the lane width. Rerun after changing a value here; the
# output is committed so the scenario needs nothing but netconvert.
import math

RADIUS_M = 637.0
SPEED_MPS = 100 / 3.6  # 27.78 m/s, the report's speed limit
LANES = 3
LANE_WIDTH_M = 3.2     # SUMO's default lane width: the band is 637 ± 4.8 m


def shape(first_deg, last_deg):
    pts = []
    for d in range(first_deg, last_deg + 1):
        a = math.radians(d)
        pts.append(f"{RADIUS_M * math.cos(a):.2f},{RADIUS_M * math.sin(a):.2f}")
    return " ".join(pts)


def edge(edge_id, src, dst, first_deg, last_deg):
    return (f'    <edge id="{edge_id}" from="{src}" to="{dst}" priority="1" numLanes="{LANES}"\n'
            f'          speed="{SPEED_MPS:.2f}" width="{LANE_WIDTH_M}" spreadType="center"\n'
            f'          shape="{shape(first_deg, last_deg)}"/>\n')


with open("ring.edg.xml", "w") as f:
    f.write('<?xml version="1.0" encoding="UTF-8"?>\n')
    f.write("<!-- SPDX-License-Identifier: MIT -->\n")
    f.write("<!-- The ring highway (report §3.1, D1), written by make-edges.py: do not edit by hand.\n"
            "     Two half circles, counter-clockwise: north runs from (637,0) over (0,637) to\n"
            "     (-637,0), south back over (0,-637), so each edge joins two distinct nodes.\n"
            "     numLanes=3, speed 100 km/h: the report's road. width 3.2 m: SUMO's default lane.\n"
            "     spreadType=center: the shape is the middle of the carriageway, so the lanes lie\n"
            "     at radii 640.2 (lane 0, outer, the right-hand lane), 637.0 and 633.8 m.\n"
            "     priority is irrelevant (no crossing traffic) but fixed so nothing is guessed. -->\n")
    f.write("<edges>\n")
    f.write(edge("north", "east", "west", 0, 180))
    f.write(edge("south", "west", "east", 180, 360))
    f.write("</edges>\n")
