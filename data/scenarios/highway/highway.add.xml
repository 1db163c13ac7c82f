<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: MIT -->
<!-- The motorway's vehicle types: cars, aggressive cars (short headway,
     eager lane changes) and ambulances (vClass emergency, which davn's
     trace marks as emergency vehicles). -->
<additional>
    <vType id="car" vClass="passenger" length="5.0" minGap="2.5" maxSpeed="55.56" accel="2.6" decel="4.5"
           sigma="0.5" tau="1.0" speedDev="0.1"/>
    <vType id="aggressive" vClass="passenger" length="5.0" minGap="1.0" maxSpeed="55.56" accel="3.5" decel="4.5"
           sigma="0.7" tau="0.6" speedFactor="1.2" speedDev="0.1" lcAssertive="2.0" lcSpeedGain="2.0"/>
    <vType id="ambulance" vClass="emergency" guiShape="emergency" length="6.5" minGap="2.5" maxSpeed="55.56"
           accel="2.6" decel="4.5" sigma="0.2" tau="1.0" speedFactor="1.3" speedDev="0.05"/>
</additional>
