<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: MIT -->
<!-- The three vehicle kinds of the ring scenario (report §3.1, D2): Krauss car
     following, LC2013 lane changing. `davn traffic` assigns them to vehicles by
     their ids: ordinary, aggressive, emergency.
     Collisions come only from the aggressive drivers' behaviour below; SUMO's
     collision detection stays at its strictest (collision.mingap-factor 0: only
     an actual overlap counts), set in the run's .sumocfg. -->
<additional>

    <!-- Ordinary drivers: SUMO's own defaults for a passenger car, written out so
         that nothing depends on a SUMO version's defaults. -->
    <vType id="ordinary" vClass="passenger"
           carFollowModel="Krauss" laneChangeModel="LC2013"
           length="5.0"
           minGap="2.5"
           maxSpeed="55.56"
           accel="2.6"
           decel="4.5"
           emergencyDecel="9.0"
           sigma="0.5"
           tau="1.0"
           speedFactor="1.0"
           speedDev="0.1"/>
    <!-- length 5 m, minGap 2.5 m: a mid-size car and the usual standstill gap.
         maxSpeed 200 km/h: the car could go faster than the limit; the limit
         (100 km/h) times speedFactor is what it drives. davn relies on no type
         exceeding 200 km/h to size the repeated routes.
         accel 2.6, decel 4.5, emergencyDecel 9 m/s^2: SUMO's passenger values.
         sigma 0.5: Krauss' driver imperfection (random slowing), SUMO's default.
         tau 1.0 s: the desired time headway, SUMO's default; at least the 0.4 s
         step, so these drivers never cause a collision by following too close.
         speedFactor 1.0, speedDev 0.1: drivers keep the limit on average, with a
         10 % spread between drivers. -->

    <!-- Aggressive drivers: follow too close, react late, speed, and force
         their way into gaps. These make real collisions happen (D2). -->
    <vType id="aggressive" vClass="passenger"
           carFollowModel="Krauss" laneChangeModel="LC2013"
           length="5.0"
           minGap="1.0"
           maxSpeed="55.56"
           accel="3.5"
           decel="4.5"
           emergencyDecel="9.0"
           sigma="0.9"
           tau="0.2"
           actionStepLength="0.8"
           speedFactor="1.3"
           speedDev="0.1"
           lcAssertive="5"
           lcCooperative="0.1"
           lcKeepRight="0.1"
           lcSpeedGain="10"/>
    <!-- minGap 1.0 m: stops closer to the car ahead than the 2.5 m of others.
         accel 3.5 m/s^2: accelerates harder than ordinary cars (2.6).
         decel and emergencyDecel as ordinary cars: the same brakes.
         sigma 0.9: erratic speed keeping (0 perfect, 1 worst).
         tau 0.2 s: tailgating; shorter than the 0.4 s step, so the driver
         cannot always brake in time when the car ahead slows (SUMO warns about
         this at start-up: that is the point).
         actionStepLength 0.8 s: decides speed and lanes every second step only,
         i.e. reacts late; with tau 0.2 s this is what turns close calls into
         collisions (with 0.4 s none happened in test runs, with 1.2 s hundreds
         per hour).
         speedFactor 1.3, speedDev 0.1: drives 130 km/h on average where the
         limit is 100, and so keeps catching up with slower cars.
         lcAssertive 5: accepts gaps a fifth of the safe size when changing lane.
         lcCooperative 0.1: hardly ever makes room for others.
         lcKeepRight 0.1: ignores the keep-right rule, stays in the fast lanes.
         lcSpeedGain 10: changes lane for even a small speed gain. -->

    <!-- Emergency vehicles: blue lights; the bluelight device makes the
         vehicles around them yield (renaming their types to "ordinary@vN" etc.
         while they do: docs/TRAFFIC.md). -->
    <vType id="emergency" vClass="emergency"
           carFollowModel="Krauss" laneChangeModel="LC2013"
           length="6.5"
           minGap="2.5"
           maxSpeed="55.56"
           accel="2.6"
           decel="4.5"
           emergencyDecel="9.0"
           sigma="0.2"
           tau="1.0"
           speedFactor="1.3"
           speedDev="0.05">
        <param key="has.bluelight.device" value="true"/>
    </vType>
    <!-- vClass emergency: SUMO's class for ambulances and the like (D2).
         length 6.5 m: SUMO's default for the emergency class (a van-sized
         ambulance).
         sigma 0.2: a trained, steady driver.
         tau 1.0 s: keeps a safe headway; emergency vehicles are not meant to
         collide.
         speedFactor 1.3, speedDev 0.05: on a call, drives about 130 km/h.
         has.bluelight.device: the bluelight device (D2, D25), reaction
         distance 25 m (SUMO's default). -->

</additional>
