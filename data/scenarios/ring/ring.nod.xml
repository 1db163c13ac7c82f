<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: MIT -->
<!-- The two nodes where the half-circle edges of ring.edg.xml meet, on the
     ring's middle line (radius 637 m around (0,0), report §3.1, D1).
     type="priority": the default for a plain two-edge node; with
     netconvert's no-internal-links there is no junction lane to cross, so
     no right-of-way rule ever applies. -->
<nodes>
    <node id="east" x="637.00" y="0.00" type="priority"/>
    <node id="west" x="-637.00" y="0.00" type="priority"/>
</nodes>
