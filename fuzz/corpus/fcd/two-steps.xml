<?xml version="1.0" encoding="UTF-8"?>
<!-- generated on 2026-12-14 01:19:40 by Eclipse SUMO sumo Version 1.15.0
-->
<fcd-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance">
    <timestep time="0.00">
        <vehicle id="a" x="1.50" y="-2.25" angle="90.00" type="car" speed="10.00" pos="5.10" lane="e_0" slope="0.00" acceleration="0.50" leaderID="b" leaderSpeed="11.00" leaderGap="20.50"/>
        <vehicle id="b" x="3.00" y="4.00" angle="90.00" type="car" speed="11.00" pos="30.00" lane="e_0" slope="0.00" acceleration="0.00" leaderID="" leaderSpeed="-1" leaderGap="-1"/>
    </timestep>
    <timestep time="0.40">
        <vehicle id="b" x="3.40" y="4.00" angle="90.00" type="car@a" speed="11.00" pos="34.40" lane="e_1" slope="0.00" acceleration="0.00" leaderID="" leaderSpeed="-1" leaderGap="-1"/>
    </timestep>
    <timestep time="0.80"/>
</fcd-export>
