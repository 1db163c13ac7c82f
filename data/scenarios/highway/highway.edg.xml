<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: MIT -->
<!-- Three motorway lanes at 100 km/h (27.78 m/s), the report's limit; the
     ramps have one lane at 60 km/h. Edges eastbound only, as one
     carriageway of a motorway. -->
<edges>
    <edge id="main_1" from="west" to="merge" numLanes="3" speed="27.78" priority="3"/>
    <edge id="main_2" from="merge" to="diverge" numLanes="3" speed="27.78" priority="3"/>
    <edge id="main_3" from="diverge" to="east" numLanes="3" speed="27.78" priority="3"/>
    <edge id="on_ramp" from="ramp_in" to="merge" numLanes="1" speed="16.67" priority="1"/>
    <edge id="off_ramp" from="diverge" to="ramp_out" numLanes="1" speed="16.67" priority="1"/>
</edges>
