<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: MIT -->
<!-- A straight 2 km motorway from west to east, with an on-ramp joining at
     600 m and an off-ramp leaving at 1400 m (docs/SCENARIOS.md). -->
<nodes>
    <node id="west" x="0.00" y="0.00"/>
    <node id="merge" x="600.00" y="0.00" type="priority"/>
    <node id="diverge" x="1400.00" y="0.00" type="priority"/>
    <node id="east" x="2000.00" y="0.00"/>
    <node id="ramp_in" x="300.00" y="-120.00"/>
    <node id="ramp_out" x="1700.00" y="-120.00"/>
</nodes>
