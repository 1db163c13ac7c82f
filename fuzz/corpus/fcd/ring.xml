<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-14 01:35:22 by Eclipse SUMO sumo Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/sumoConfiguration.xsd">

    <input>
        <net-file value="ring.net.xml"/>
        <route-files value="routes.rou.xml"/>
        <additional-files value="scenario/vtypes.add.xml"/>
    </input>

    <output>
        <fcd-output value="fcd.xml.gz"/>
        <fcd-output.acceleration value="true"/>
        <fcd-output.max-leader-distance value="100"/>
        <collision-output value="collisions.xml"/>
    </output>

    <time>
        <begin value="0"/>
        <end value="1848.00"/>
        <step-length value="0.4"/>
    </time>

    <processing>
        <step-method.ballistic value="true"/>
        <collision.action value="warn"/>
        <collision.mingap-factor value="0"/>
        <time-to-teleport value="-1"/>
    </processing>

    <report>
        <log value="sumo.log"/>
        <step-log.period value="25"/>
    </report>

    <fcd_device>
        <device.fcd.begin value="1808.00"/>
    </fcd_device>

    <random_number>
        <seed value="1"/>
    </random_number>

</configuration>
-->

<fcd-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/fcd_file.xsd">
    <timestep time="1808.00">
        <vehicle id="v0" x="399.92" y="491.68" angle="309.49" type="aggressive" speed="32.65" pos="565.57" lane="north_2" slope="0.00" acceleration="1.96" leaderID="v5" leaderSpeed="32.44" leaderGap="18.35"/>
        <vehicle id="v1" x="559.10" y="-298.48" angle="28.51" type="aggressive" speed="32.85" pos="1688.89" lane="south_2" slope="0.00" acceleration="-0.35" leaderID="v26" leaderSpeed="35.56" leaderGap="227.58"/>
        <vehicle id="v10" x="429.96" y="-465.63" angle="47.49" type="aggressive" speed="29.90" pos="1475.57" lane="south_2" slope="0.00" acceleration="2.87" leaderID="v12" leaderSpeed="31.80" leaderGap="11.78"/>
        <vehicle id="v11" x="55.73" y="631.34" angle="275.50" type="aggressive" speed="33.37" pos="944.49" lane="north_2" slope="0.00" acceleration="-1.19" leaderID="v37" leaderSpeed="33.17" leaderGap="55.70"/>
        <vehicle id="v12" x="442.08" y="-454.15" angle="46.02" type="aggressive" speed="31.80" pos="1492.35" lane="south_2" slope="0.00" acceleration="0.84" leaderID="v14" leaderSpeed="30.92" leaderGap="27.00"/>
        <vehicle id="v13" x="417.04" y="485.70" angle="310.75" type="aggressive" speed="28.75" pos="548.57" lane="north_0" slope="0.00" acceleration="1.31" leaderID="v30" leaderSpeed="31.08" leaderGap="574.18"/>
        <vehicle id="v14" x="464.33" y="-431.38" angle="43.24" type="aggressive" speed="30.92" pos="1524.36" lane="south_2" slope="0.00" acceleration="0.77" leaderID="v16" leaderSpeed="29.99" leaderGap="29.58"/>
        <vehicle id="v15" x="153.84" y="614.84" angle="284.50" type="aggressive" speed="34.18" pos="844.39" lane="north_2" slope="0.00" acceleration="1.53" leaderID="v11" leaderSpeed="33.37" leaderGap="95.10"/>
        <vehicle id="v16" x="487.05" y="-405.55" angle="40.01" type="aggressive" speed="29.99" pos="1558.94" lane="south_2" slope="0.00" acceleration="1.77" leaderID="v18" leaderSpeed="25.13" leaderGap="11.39"/>
        <vehicle id="v17" x="-175.49" y="-609.01" angle="106.45" type="aggressive" speed="32.94" pos="821.85" lane="south_2" slope="0.00" acceleration="-2.18" leaderID="v25" leaderSpeed="33.60" leaderGap="18.73"/>
        <vehicle id="v18" x="497.32" y="-392.88" angle="38.51" type="aggressive" speed="25.13" pos="1575.33" lane="south_2" slope="0.00" acceleration="-4.50" leaderID="v22" leaderSpeed="25.66" leaderGap="25.24"/>
        <vehicle id="v19" x="546.97" y="-320.16" angle="30.48" type="aggressive" speed="35.06" pos="1663.92" lane="south_2" slope="0.00" acceleration="3.38" leaderID="v1" leaderSpeed="32.85" leaderGap="19.97"/>
        <vehicle id="v2" x="-295.59" y="-567.85" angle="117.46" type="aggressive" speed="32.14" pos="694.82" lane="south_0" slope="0.00" acceleration="0.46" leaderID="" leaderSpeed="-1" leaderGap="-1"/>
        <vehicle id="v20" x="476.30" y="422.94" angle="318.50" type="aggressive" speed="32.57" pos="462.47" lane="north_1" slope="0.00" acceleration="-1.03" leaderID="v9" leaderSpeed="29.71" leaderGap="172.98"/>
        <vehicle id="v21" x="357.71" y="523.19" angle="304.54" type="aggressive" speed="31.62" pos="618.53" lane="north_2" slope="0.00" acceleration="-1.52" leaderID="v35" leaderSpeed="32.04" leaderGap="124.20"/>
        <vehicle id="v22" x="515.39" y="-368.84" angle="35.60" type="aggressive" speed="25.66" pos="1605.57" lane="south_2" slope="0.00" acceleration="0.89" leaderID="v23" leaderSpeed="31.84" leaderGap="21.92"/>
        <vehicle id="v23" x="530.53" y="-346.74" angle="33.49" type="aggressive" speed="31.84" pos="1632.49" lane="south_2" slope="0.00" acceleration="3.32" leaderID="v19" leaderSpeed="35.06" leaderGap="26.42"/>
        <vehicle id="v24" x="633.43" y="-21.38" angle="2.34" type="aggressive" speed="30.82" pos="1979.79" lane="south_2" slope="0.00" acceleration="0.72" leaderID="v29" leaderSpeed="35.28" leaderGap="25.66"/>
        <vehicle id="v25" x="-152.69" y="-615.12" angle="104.37" type="aggressive" speed="33.60" pos="845.58" lane="south_2" slope="0.00" acceleration="0.12" leaderID="v39" leaderSpeed="33.71" leaderGap="234.33"/>
        <vehicle id="v26" x="628.81" y="-79.20" angle="7.48" type="aggressive" speed="35.56" pos="1921.47" lane="south_2" slope="0.00" acceleration="-2.44" leaderID="v27" leaderSpeed="31.07" leaderGap="29.18"/>
        <vehicle id="v27" x="632.17" y="-45.36" angle="4.51" type="aggressive" speed="31.07" pos="1955.65" lane="south_2" slope="0.00" acceleration="-9.00" leaderID="v24" leaderSpeed="30.82" leaderGap="19.14"/>
        <vehicle id="v28" x="632.59" y="38.84" angle="356.53" type="aggressive" speed="34.41" pos="38.95" lane="north_2" slope="0.00" acceleration="1.52" leaderID="v33" leaderSpeed="34.44" leaderGap="19.37"/>
        <vehicle id="v29" x="633.72" y="9.34" angle="359.48" type="aggressive" speed="35.28" pos="9.28" lane="north_2" slope="0.00" acceleration="2.77" leaderID="v28" leaderSpeed="34.41" leaderGap="24.68"/>
        <vehicle id="v3" x="-12.08" y="636.88" angle="269.30" type="aggressive" speed="32.77" pos="1012.66" lane="north_1" slope="0.00" acceleration="2.99" leaderID="v4" leaderSpeed="31.38" leaderGap="239.87"/>
        <vehicle id="v30" x="-126.93" y="627.47" angle="258.52" type="aggressive" speed="31.08" pos="1127.75" lane="north_0" slope="0.00" acceleration="0.76" leaderID="v32" leaderSpeed="28.83" leaderGap="308.64"/>
        <vehicle id="v31" x="635.27" y="-46.77" angle="4.49" type="aggressive" speed="36.29" pos="1954.49" lane="south_1" slope="0.00" acceleration="0.70" leaderID="v34" leaderSpeed="34.59" leaderGap="120.05"/>
        <vehicle id="v32" x="-408.43" y="492.96" angle="230.52" type="aggressive" speed="28.83" pos="1441.39" lane="north_0" slope="0.00" acceleration="-0.03" leaderID="" leaderSpeed="-1" leaderGap="-1"/>
        <vehicle id="v33" x="630.64" y="63.00" angle="354.50" type="aggressive" speed="34.44" pos="63.32" lane="north_2" slope="0.00" acceleration="0.32" leaderID="v38" leaderSpeed="33.37" leaderGap="427.94"/>
        <vehicle id="v34" x="632.16" y="78.30" angle="353.36" type="aggressive" speed="34.59" pos="78.37" lane="north_1" slope="0.00" acceleration="1.70" leaderID="v20" leaderSpeed="32.57" leaderGap="379.10"/>
        <vehicle id="v35" x="245.00" y="584.51" angle="292.91" type="aggressive" speed="32.04" pos="747.73" lane="north_2" slope="0.00" acceleration="-1.20" leaderID="v6" leaderSpeed="32.26" leaderGap="67.38"/>
        <vehicle id="v36" x="423.83" y="471.24" angle="312.43" type="aggressive" speed="31.63" pos="533.95" lane="north_2" slope="0.00" acceleration="0.37" leaderID="v0" leaderSpeed="32.65" leaderGap="26.62"/>
        <vehicle id="v37" x="-4.58" y="633.76" angle="269.56" type="aggressive" speed="33.17" pos="1005.19" lane="north_2" slope="0.00" acceleration="1.35" leaderID="" leaderSpeed="-1" leaderGap="-1"/>
        <vehicle id="v38" x="450.94" y="445.35" angle="315.51" type="aggressive" speed="33.37" pos="496.26" lane="north_2" slope="0.00" acceleration="2.84" leaderID="v36" leaderSpeed="31.63" leaderGap="32.69"/>
        <vehicle id="v39" x="83.65" y="-628.23" angle="82.52" type="aggressive" speed="33.71" pos="1084.91" lane="south_2" slope="0.00" acceleration="0.56" leaderID="v8" leaderSpeed="27.38" leaderGap="353.08"/>
        <vehicle id="v4" x="-250.00" y="585.88" angle="247.25" type="aggressive" speed="31.38" pos="1257.53" lane="north_1" slope="0.00" acceleration="0.81" leaderID="" leaderSpeed="-1" leaderGap="-1"/>
        <vehicle id="v5" x="381.64" y="506.01" angle="307.47" type="aggressive" speed="32.44" pos="588.92" lane="north_2" slope="0.00" acceleration="1.89" leaderID="v21" leaderSpeed="31.62" leaderGap="24.61"/>
        <vehicle id="v6" x="177.15" y="608.52" angle="286.45" type="aggressive" speed="32.26" pos="820.11" lane="north_2" slope="0.00" acceleration="1.80" leaderID="v15" leaderSpeed="34.18" leaderGap="19.28"/>
        <vehicle id="v7" x="551.62" y="-318.57" angle="30.49" type="aggressive" speed="33.87" pos="1667.66" lane="south_1" slope="0.00" acceleration="0.92" leaderID="v31" leaderSpeed="36.29" leaderGap="281.83"/>
        <vehicle id="v8" x="405.60" y="-487.00" angle="50.51" type="aggressive" speed="27.38" pos="1443.00" lane="south_2" slope="0.00" acceleration="-6.25" leaderID="v10" leaderSpeed="29.90" leaderGap="27.57"/>
        <vehicle id="v9" x="341.21" y="537.89" angle="302.52" type="aggressive" speed="29.71" pos="640.45" lane="north_1" slope="0.00" acceleration="-0.22" leaderID="v3" leaderSpeed="32.77" leaderGap="367.21"/>
    </timestep>
    <timestep time="1808.40">
        <vehicle id="v0" x="389.66" y="499.86" angle="308.36" type="aggressive" speed="33.29" pos="578.76" lane="north_2" slope="0.00" acceleration="1.61" leaderID="v5" leaderSpeed="33.77" leaderGap="18.40"/>
        <vehicle id="v1" x="565.22" y="-286.74" angle="27.28" type="aggressive" speed="33.69" pos="1702.20" lane="south_2" slope="0.00" acceleration="2.10" leaderID="v26" leaderSpeed="33.01" leaderGap="227.98"/>
        <vehicle id="v10" x="438.67" y="-457.45" angle="46.54" type="aggressive" speed="30.16" pos="1487.58" lane="south_2" slope="0.00" acceleration="0.63" leaderID="v12" leaderSpeed="32.25" leaderGap="12.58"/>
        <vehicle id="v11" x="42.52" y="632.36" angle="274.16" type="aggressive" speed="33.25" pos="957.81" lane="north_2" slope="0.00" acceleration="-0.30" leaderID="v37" leaderSpeed="32.31" leaderGap="55.47"/>
        <vehicle id="v12" x="451.12" y="-445.17" angle="44.65" type="aggressive" speed="32.25" pos="1505.16" lane="south_2" slope="0.00" acceleration="1.12" leaderID="v14" leaderSpeed="32.14" leaderGap="26.81"/>
        <vehicle id="v13" x="408.30" y="493.08" angle="309.66" type="aggressive" speed="28.19" pos="559.96" lane="north_0" slope="0.00" acceleration="-1.39" leaderID="v30" leaderSpeed="30.92" leaderGap="575.19"/>
        <vehicle id="v14" x="472.77" y="-422.10" angle="41.98" type="aggressive" speed="32.14" pos="1536.97" lane="south_2" slope="0.00" acceleration="3.03" leaderID="v16" leaderSpeed="26.39" leaderGap="28.25"/>
        <vehicle id="v15" x="140.63" y="617.98" angle="283.10" type="aggressive" speed="34.07" pos="858.04" lane="north_2" slope="0.00" acceleration="-0.28" leaderID="v11" leaderSpeed="33.25" leaderGap="94.77"/>
        <vehicle id="v16" x="494.15" y="-396.86" angle="38.98" type="aggressive" speed="26.39" pos="1570.22" lane="south_2" slope="0.00" acceleration="-9.00" leaderID="v18" leaderSpeed="26.35" leaderGap="10.41"/>
        <vehicle id="v17" x="-162.74" y="-612.54" angle="105.24" type="aggressive" speed="33.56" pos="835.15" lane="south_2" slope="0.00" acceleration="1.55" leaderID="v25" leaderSpeed="33.22" leaderGap="18.80"/>
        <vehicle id="v18" x="503.60" y="-384.79" angle="37.47" type="aggressive" speed="26.35" pos="1585.63" lane="south_2" slope="0.00" acceleration="3.06" leaderID="v22" leaderSpeed="26.19" leaderGap="25.31"/>
        <vehicle id="v19" x="553.72" y="-308.35" angle="29.46" type="aggressive" speed="33.26" pos="1677.58" lane="south_2" slope="0.00" acceleration="-4.50" leaderID="v1" leaderSpeed="33.69" leaderGap="19.62"/>
        <vehicle id="v2" x="-283.93" y="-573.77" angle="116.52" type="aggressive" speed="32.91" pos="707.82" lane="south_0" slope="0.00" acceleration="1.92" leaderID="" leaderSpeed="-1" leaderGap="-1"/>
        <vehicle id="v20" x="467.54" y="432.61" angle="317.48" type="aggressive" speed="32.64" pos="475.51" lane="north_1" slope="0.00" acceleration="0.19" leaderID="v9" leaderSpeed="30.45" leaderGap="171.97"/>
        <vehicle id="v21" x="347.07" y="530.31" angle="303.49" type="aggressive" speed="32.72" pos="631.40" lane="north_2" slope="0.00" acceleration="2.74" leaderID="v35" leaderSpeed="32.25" leaderGap="124.19"/>
        <vehicle id="v22" x="521.33" y="-360.40" angle="34.77" type="aggressive" speed="26.19" pos="1615.94" lane="south_2" slope="0.00" acceleration="1.33" leaderID="v23" leaderSpeed="32.56" leaderGap="24.43"/>
        <vehicle id="v23" x="537.44" y="-335.95" angle="32.50" type="aggressive" speed="32.56" pos="1645.37" lane="south_2" slope="0.00" acceleration="1.78" leaderID="v19" leaderSpeed="33.26" leaderGap="27.21"/>
        <vehicle id="v24" x="633.72" y="-9.02" angle="1.10" type="aggressive" speed="31.29" pos="1992.21" lane="south_2" slope="0.00" acceleration="1.18" leaderID="v29" leaderSpeed="36.24" leaderGap="27.54"/>
        <vehicle id="v25" x="-139.75" y="-618.18" angle="102.93" type="aggressive" speed="33.22" pos="858.95" lane="south_2" slope="0.00" acceleration="-0.95" leaderID="v39" leaderSpeed="32.82" leaderGap="234.27"/>
        <vehicle id="v26" x="630.39" y="-65.64" angle="6.41" type="aggressive" speed="33.01" pos="1935.18" lane="south_2" slope="0.00" acceleration="-6.38" leaderID="v27" leaderSpeed="32.02" leaderGap="28.08"/>
        <vehicle id="v27" x="632.94" y="-32.83" angle="3.41" type="aggressive" speed="32.02" pos="1968.26" lane="south_2" slope="0.00" acceleration="2.36" leaderID="v24" leaderSpeed="31.29" leaderGap="18.94"/>
        <vehicle id="v28" x="631.58" y="52.77" angle="355.49" type="aggressive" speed="35.79" pos="52.99" lane="north_2" slope="0.00" acceleration="3.46" leaderID="v33" leaderSpeed="34.44" leaderGap="19.10"/>
        <vehicle id="v29" x="633.35" y="23.56" angle="358.21" type="aggressive" speed="36.24" pos="23.58" lane="north_2" slope="0.00" acceleration="2.39" leaderID="v28" leaderSpeed="35.79" leaderGap="24.41"/>
        <vehicle id="v3" x="-25.15" y="636.48" angle="267.93" type="aggressive" speed="32.65" pos="1025.75" lane="north_1" slope="0.00" acceleration="-0.29" leaderID="v4" leaderSpeed="31.12" leaderGap="239.29"/>
        <vehicle id="v30" x="-139.12" y="624.88" angle="257.48" type="aggressive" speed="30.92" pos="1140.15" lane="north_0" slope="0.00" acceleration="-0.40" leaderID="v32" leaderSpeed="27.78" leaderGap="307.57"/>
        <vehicle id="v31" x="636.18" y="-32.20" angle="3.27" type="aggressive" speed="36.73" pos="1969.09" lane="south_1" slope="0.00" acceleration="1.10" leaderID="v34" leaderSpeed="34.77" leaderGap="119.32"/>
        <vehicle id="v32" x="-417.13" y="485.62" angle="229.47" type="aggressive" speed="27.78" pos="1452.71" lane="north_0" slope="0.00" acceleration="-2.64" leaderID="" leaderSpeed="-1" leaderGap="-1"/>
        <vehicle id="v33" x="629.14" y="76.62" angle="353.47" type="aggressive" speed="34.44" pos="77.10" lane="north_2" slope="0.00" acceleration="0.00" leaderID="v38" leaderSpeed="33.39" leaderGap="427.52"/>
        <vehicle id="v34" x="630.29" y="92.04" angle="351.83" type="aggressive" speed="34.77" pos="92.24" lane="north_1" slope="0.00" acceleration="0.45" leaderID="v20" leaderSpeed="32.64" leaderGap="378.27"/>
        <vehicle id="v35" x="233.15" y="589.33" angle="291.56" type="aggressive" speed="32.25" pos="760.59" lane="north_2" slope="0.00" acceleration="0.53" leaderID="v6" leaderSpeed="32.87" leaderGap="67.54"/>
        <vehicle id="v36" x="414.20" y="479.71" angle="311.08" type="aggressive" speed="32.79" pos="546.84" lane="north_2" slope="0.00" acceleration="2.88" leaderID="v0" leaderSpeed="33.29" leaderGap="26.92"/>
        <vehicle id="v37" x="-17.61" y="633.53" angle="268.50" type="aggressive" speed="32.31" pos="1018.29" lane="north_2" slope="0.00" acceleration="-2.15" leaderID="" leaderSpeed="-1" leaderGap="-1"/>
        <vehicle id="v38" x="441.52" y="454.71" angle="314.49" type="aggressive" speed="33.39" pos="509.61" lane="north_2" slope="0.00" acceleration="0.04" leaderID="v36" leaderSpeed="32.79" leaderGap="32.22"/>
        <vehicle id="v39" x="96.75" y="-626.36" angle="81.53" type="aggressive" speed="32.82" pos="1098.22" lane="south_2" slope="0.00" acceleration="-2.22" leaderID="v8" leaderSpeed="28.35" leaderGap="350.92"/>
        <vehicle id="v4" x="-261.45" y="580.86" angle="245.99" type="aggressive" speed="31.12" pos="1270.04" lane="north_1" slope="0.00" acceleration="-0.64" leaderID="" leaderSpeed="-1" leaderGap="-1"/>
        <vehicle id="v5" x="371.03" y="513.83" angle="306.14" type="aggressive" speed="33.77" pos="602.17" lane="north_2" slope="0.00" acceleration="3.33" leaderID="v21" leaderSpeed="32.72" leaderGap="24.24"/>
        <vehicle id="v6" x="164.68" y="612.02" angle="285.52" type="aggressive" speed="32.87" pos="833.14" lane="north_2" slope="0.00" acceleration="1.52" leaderID="v15" leaderSpeed="34.07" leaderGap="19.91"/>
        <vehicle id="v7" x="558.17" y="-306.90" angle="29.06" type="aggressive" speed="33.04" pos="1681.04" lane="south_1" slope="0.00" acceleration="-2.07" leaderID="v31" leaderSpeed="36.73" leaderGap="283.05"/>
        <vehicle id="v8" x="414.06" y="-479.83" angle="49.51" type="aggressive" speed="28.35" pos="1454.14" lane="south_2" slope="0.00" acceleration="2.42" leaderID="v10" leaderSpeed="30.16" leaderGap="28.44"/>
        <vehicle id="v9" x="330.99" y="544.24" angle="301.50" type="aggressive" speed="30.45" pos="652.48" lane="north_1" slope="0.00" acceleration="1.87" leaderID="v3" leaderSpeed="32.65" leaderGap="368.27"/>
    </timestep>
    <timestep time="1808.80">
        <vehicle id="v0" x="379.01" y="507.96" angle="306.89" type="aggressive" speed="33.93" pos="592.21" lane="north_2" slope="0.00" acceleration="1.61" leaderID="v5" leaderSpeed="35.11" leaderGap="18.74"/>
        <vehicle id="v1" x="571.22" y="-274.56" angle="25.79" type="aggressive" speed="34.53" pos="1715.84" lane="south_2" slope="0.00" acceleration="2.10" leaderID="v26" leaderSpeed="30.46" leaderGap="227.03"/>
        <vehicle id="v10" x="447.29" y="-449.03" angle="45.51" type="aggressive" speed="30.41" pos="1499.70" lane="south_2" slope="0.00" acceleration="0.63" leaderID="v12" leaderSpeed="32.70" leaderGap="13.46"/>
        <vehicle id="v11" x="29.33" y="633.10" angle="272.71" type="aggressive" speed="33.13" pos="971.09" lane="north_2" slope="0.00" acceleration="-0.30" leaderID="v37" leaderSpeed="31.45" leaderGap="54.95"/>
        <vehicle id="v12" x="460.10" y="-435.87" angle="43.46" type="aggressive" speed="32.70" pos="1518.15" lane="south_2" slope="0.00" acceleration="1.12" leaderID="v14" leaderSpeed="33.35" leaderGap="26.91"/>
        <vehicle id="v13" x="399.59" y="500.15" angle="308.65" type="aggressive" speed="27.64" pos="571.12" lane="north_0" slope="0.00" acceleration="-1.39" leaderID="v30" leaderSpeed="30.76" leaderGap="576.36"/>
        <vehicle id="v14" x="481.35" y="-412.29" angle="40.56" type="aggressive" speed="33.35" pos="1550.06" lane="south_2" slope="0.00" acceleration="3.03" leaderID="v16" leaderSpeed="22.79" leaderGap="24.99"/>
        <vehicle id="v15" x="127.40" y="620.84" angle="281.64" type="aggressive" speed="33.96" pos="871.65" lane="north_2" slope="0.00" acceleration="-0.28" leaderID="v11" leaderSpeed="33.13" leaderGap="94.44"/>
        <vehicle id="v16" x="500.22" y="-389.19" angle="38.24" type="aggressive" speed="22.79" pos="1580.05" lane="south_2" slope="0.00" acceleration="-9.00" leaderID="v18" leaderSpeed="27.58" leaderGap="11.36"/>
        <vehicle id="v17" x="-149.67" y="-615.85" angle="103.73" type="aggressive" speed="34.18" pos="848.70" lane="south_2" slope="0.00" acceleration="1.55" leaderID="v25" leaderSpeed="32.84" leaderGap="18.46"/>
        <vehicle id="v18" x="510.04" y="-376.21" angle="36.51" type="aggressive" speed="27.58" pos="1596.41" lane="south_2" slope="0.00" acceleration="3.06" leaderID="v22" leaderSpeed="26.73" leaderGap="25.11"/>
        <vehicle id="v19" x="559.87" y="-297.04" angle="28.40" type="aggressive" speed="31.46" pos="1690.53" lane="south_2" slope="0.00" acceleration="-4.50" leaderID="v1" leaderSpeed="34.53" leaderGap="20.32"/>
        <vehicle id="v2" x="-271.88" y="-579.59" angle="115.51" type="aggressive" speed="33.67" pos="721.14" lane="south_0" slope="0.00" acceleration="1.92" leaderID="" leaderSpeed="-1" leaderGap="-1"/>
        <vehicle id="v20" x="458.58" y="442.12" angle="316.53" type="aggressive" speed="32.72" pos="488.58" lane="north_1" slope="0.00" acceleration="0.19" leaderID="v9" leaderSpeed="31.20" leaderGap="171.23"/>
        <vehicle id="v21" x="335.93" y="537.46" angle="302.50" type="aggressive" speed="33.81" pos="644.71" lane="north_2" slope="0.00" acceleration="2.74" leaderID="v35" leaderSpeed="32.46" leaderGap="123.83"/>
        <vehicle id="v22" x="527.25" y="-351.70" angle="33.85" type="aggressive" speed="26.73" pos="1626.52" lane="south_2" slope="0.00" acceleration="1.33" leaderID="v23" leaderSpeed="33.27" leaderGap="27.01"/>
        <vehicle id="v23" x="544.26" y="-324.77" angle="31.11" type="aggressive" speed="33.27" pos="1658.54" lane="south_2" slope="0.00" acceleration="1.78" leaderID="v19" leaderSpeed="31.46" leaderGap="26.99"/>
        <vehicle id="v24" x="633.77" y="3.74" angle="359.77" type="aggressive" speed="31.76" pos="3.65" lane="north_2" slope="0.00" acceleration="1.18" leaderID="v29" leaderSpeed="37.19" leaderGap="29.62"/>
        <vehicle id="v25" x="-126.90" y="-620.94" angle="101.53" type="aggressive" speed="32.84" pos="872.16" lane="south_2" slope="0.00" acceleration="-0.95" leaderID="v39" leaderSpeed="31.93" leaderGap="234.01"/>
        <vehicle id="v26" x="631.56" y="-53.07" angle="5.07" type="aggressive" speed="30.46" pos="1947.88" lane="south_2" slope="0.00" acceleration="-6.38" leaderID="v27" leaderSpeed="32.96" leaderGap="28.38"/>
        <vehicle id="v27" x="633.47" y="-19.91" angle="2.05" type="aggressive" speed="32.96" pos="1981.26" lane="south_2" slope="0.00" acceleration="2.36" leaderID="v24" leaderSpeed="31.76" leaderGap="18.56"/>
        <vehicle id="v28" x="630.22" y="67.22" angle="354.29" type="aggressive" speed="37.17" pos="67.59" lane="north_2" slope="0.00" acceleration="3.46" leaderID="v33" leaderSpeed="34.44" leaderGap="18.28"/>
        <vehicle id="v29" x="632.63" y="38.16" angle="356.53" type="aggressive" speed="37.19" pos="38.27" lane="north_2" slope="0.00" acceleration="2.39" leaderID="v28" leaderSpeed="37.17" leaderGap="24.32"/>
        <vehicle id="v3" x="-38.17" y="635.83" angle="266.52" type="aggressive" speed="32.54" pos="1038.78" lane="north_1" slope="0.00" acceleration="-0.29" leaderID="v4" leaderSpeed="30.87" leaderGap="238.65"/>
        <vehicle id="v30" x="-151.19" y="622.07" angle="256.54" type="aggressive" speed="30.76" pos="1152.49" lane="north_0" slope="0.00" acceleration="-0.40" leaderID="v32" leaderSpeed="26.73" leaderGap="306.13"/>
        <vehicle id="v31" x="636.74" y="-17.43" angle="1.53" type="aggressive" speed="37.18" pos="1983.87" lane="south_1" slope="0.00" acceleration="1.10" leaderID="v34" leaderSpeed="34.95" leaderGap="118.48"/>
        <vehicle id="v32" x="-425.38" y="478.42" angle="228.52" type="aggressive" speed="26.73" pos="1463.62" lane="north_0" slope="0.00" acceleration="-2.64" leaderID="" leaderSpeed="-1" leaderGap="-1"/>
        <vehicle id="v33" x="627.33" y="90.21" angle="352.12" type="aggressive" speed="34.44" pos="90.87" lane="north_2" slope="0.00" acceleration="0.00" leaderID="v38" leaderSpeed="33.41" leaderGap="427.10"/>
        <vehicle id="v34" x="628.12" y="105.82" angle="350.47" type="aggressive" speed="34.95" pos="106.19" lane="north_1" slope="0.00" acceleration="0.45" leaderID="v20" leaderSpeed="32.72" leaderGap="377.39"/>
        <vehicle id="v35" x="221.13" y="593.94" angle="290.48" type="aggressive" speed="32.46" pos="773.53" lane="north_2" slope="0.00" acceleration="0.53" leaderID="v6" leaderSpeed="33.48" leaderGap="67.87"/>
        <vehicle id="v36" x="404.06" y="488.27" angle="309.62" type="aggressive" speed="33.94" pos="560.18" lane="north_2" slope="0.00" acceleration="2.88" leaderID="v0" leaderSpeed="33.93" leaderGap="27.02"/>
        <vehicle id="v37" x="-30.29" y="633.06" angle="267.51" type="aggressive" speed="31.45" pos="1031.04" lane="north_2" slope="0.00" acceleration="-2.15" leaderID="" leaderSpeed="-1" leaderGap="-1"/>
        <vehicle id="v38" x="431.88" y="463.87" angle="313.37" type="aggressive" speed="33.41" pos="522.97" lane="north_2" slope="0.00" acceleration="0.04" leaderID="v36" leaderSpeed="33.94" leaderGap="32.21"/>
        <vehicle id="v39" x="109.46" y="-624.27" angle="80.47" type="aggressive" speed="31.93" pos="1111.17" lane="south_2" slope="0.00" acceleration="-2.22" leaderID="v8" leaderSpeed="29.32" leaderGap="349.51"/>
        <vehicle id="v4" x="-272.70" y="575.65" angle="244.71" type="aggressive" speed="30.87" pos="1282.43" lane="north_1" slope="0.00" acceleration="-0.64" leaderID="" leaderSpeed="-1" leaderGap="-1"/>
        <vehicle id="v5" x="359.83" y="521.73" angle="304.63" type="aggressive" speed="35.11" pos="615.94" lane="north_2" slope="0.00" acceleration="3.33" leaderID="v21" leaderSpeed="33.81" leaderGap="23.77"/>
        <vehicle id="v6" x="151.89" y="615.31" angle="284.20" type="aggressive" speed="33.48" pos="846.40" lane="north_2" slope="0.00" acceleration="1.52" leaderID="v15" leaderSpeed="33.96" leaderGap="20.24"/>
        <vehicle id="v7" x="564.34" y="-295.40" angle="27.67" type="aggressive" speed="32.21" pos="1694.09" lane="south_1" slope="0.00" acceleration="-2.07" leaderID="v31" leaderSpeed="37.18" leaderGap="284.79"/>
        <vehicle id="v8" x="422.68" y="-472.26" angle="48.48" type="aggressive" speed="29.32" pos="1465.68" lane="south_2" slope="0.00" acceleration="2.42" leaderID="v10" leaderSpeed="30.41" leaderGap="29.02"/>
        <vehicle id="v9" x="320.39" y="550.54" angle="300.49" type="aggressive" speed="31.20" pos="664.81" lane="north_1" slope="0.00" acceleration="1.87" leaderID="v3" leaderSpeed="32.54" leaderGap="368.97"/>
    </timestep>
</fcd-export>
