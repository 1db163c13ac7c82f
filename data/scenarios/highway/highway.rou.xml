<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: MIT -->
<!-- Flows over the whole run (SUMO's own format; the scale of davn traffic
     multiplies them): through traffic, traffic joining from the on-ramp and
     traffic leaving by the off-ramp. 3000 veh/h in all at scale 1. -->
<routes>
    <route id="through" edges="main_1 main_2 main_3"/>
    <route id="joining" edges="on_ramp main_2 main_3"/>
    <route id="leaving" edges="main_1 main_2 off_ramp"/>
    <flow id="through_car" type="car" route="through" begin="0" end="86400" vehsPerHour="1700" departLane="best" departSpeed="max"/>
    <flow id="through_aggressive" type="aggressive" route="through" begin="0" end="86400" vehsPerHour="400" departLane="best" departSpeed="max"/>
    <flow id="through_ambulance" type="ambulance" route="through" begin="0" end="86400" vehsPerHour="60" departLane="best" departSpeed="max"/>
    <flow id="joining_car" type="car" route="joining" begin="0" end="86400" vehsPerHour="500" departLane="best" departSpeed="max"/>
    <flow id="leaving_car" type="car" route="leaving" begin="0" end="86400" vehsPerHour="340" departLane="best" departSpeed="max"/>
</routes>
