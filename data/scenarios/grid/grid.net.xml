<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 1970-01-01 00:00:00 by Eclipse SUMO netgenerate Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <grid_network>
        <grid value="true"/>
        <grid.number value="5"/>
        <grid.length value="200"/>
    </grid_network>

    <output>
        <output-file value="grid.net.xml"/>
    </output>

    <building_defaults>
        <default.lanenumber value="2"/>
        <default.speed value="13.89"/>
        <default-junction-type value="traffic_light"/>
    </building_defaults>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,800.00,800.00" origBoundary="0.00,0.00,800.00,800.00" projParameter="!"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" speed="8.96" length="18.06" shape="-4.80,6.40 -4.10,1.50 -2.00,-2.00 1.50,-4.10 6.40,-4.80"/>
        <lane id=":A0_0_1" index="1" speed="7.66" length="12.90" shape="-1.60,6.40 -1.10,2.90 0.40,0.40 2.90,-1.10 6.40,-1.60"/>
    </edge>
    <edge id=":A0_2" function="internal">
        <lane id=":A0_2_0" index="0" speed="3.90" length="2.58" shape="6.40,4.80 5.70,4.90 5.20,5.20 4.90,5.70 4.80,6.40"/>
        <lane id=":A0_2_1" index="1" speed="6.08" length="7.74" shape="6.40,1.60 4.30,1.90 2.80,2.80 1.90,4.30 1.60,6.40"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="13.89" length="20.80" shape="-4.80,210.40 -4.80,189.60"/>
        <lane id=":A1_0_1" index="1" speed="13.89" length="20.80" shape="-1.60,210.40 -1.60,189.60"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" speed="9.26" length="5.01" shape="-1.60,210.40 -0.89,205.44"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" speed="9.26" length="14.34" shape="-0.89,205.44 -0.85,205.15 1.40,201.40 5.15,199.15 10.40,198.40"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="6.51" length="9.03" shape="10.40,204.80 7.95,205.15 6.20,206.20 5.15,207.95 4.80,210.40"/>
        <lane id=":A1_3_1" index="1" speed="8.00" length="14.19" shape="10.40,201.60 6.55,202.15 3.80,203.80 2.15,206.55 1.60,210.40"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="9.26" length="19.35" shape="10.40,201.60 5.15,200.85 1.40,198.60 -0.85,194.85 -1.60,189.60"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" speed="6.51" length="9.03" shape="4.80,189.60 5.15,192.05 6.20,193.80 7.95,194.85 10.40,195.20"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" speed="13.89" length="20.80" shape="4.80,189.60 4.80,210.40"/>
        <lane id=":A1_7_1" index="1" speed="13.89" length="20.80" shape="1.60,189.60 1.60,210.40"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" speed="13.89" length="20.80" shape="-4.80,410.40 -4.80,389.60"/>
        <lane id=":A2_0_1" index="1" speed="13.89" length="20.80" shape="-1.60,410.40 -1.60,389.60"/>
    </edge>
    <edge id=":A2_2" function="internal">
        <lane id=":A2_2_0" index="0" speed="9.26" length="5.01" shape="-1.60,410.40 -0.89,405.44"/>
    </edge>
    <edge id=":A2_9" function="internal">
        <lane id=":A2_9_0" index="0" speed="9.26" length="14.34" shape="-0.89,405.44 -0.85,405.15 1.40,401.40 5.15,399.15 10.40,398.40"/>
    </edge>
    <edge id=":A2_3" function="internal">
        <lane id=":A2_3_0" index="0" speed="6.51" length="9.03" shape="10.40,404.80 7.95,405.15 6.20,406.20 5.15,407.95 4.80,410.40"/>
        <lane id=":A2_3_1" index="1" speed="8.00" length="14.19" shape="10.40,401.60 6.55,402.15 3.80,403.80 2.15,406.55 1.60,410.40"/>
    </edge>
    <edge id=":A2_5" function="internal">
        <lane id=":A2_5_0" index="0" speed="9.26" length="19.35" shape="10.40,401.60 5.15,400.85 1.40,398.60 -0.85,394.85 -1.60,389.60"/>
    </edge>
    <edge id=":A2_6" function="internal">
        <lane id=":A2_6_0" index="0" speed="6.51" length="9.03" shape="4.80,389.60 5.15,392.05 6.20,393.80 7.95,394.85 10.40,395.20"/>
    </edge>
    <edge id=":A2_7" function="internal">
        <lane id=":A2_7_0" index="0" speed="13.89" length="20.80" shape="4.80,389.60 4.80,410.40"/>
        <lane id=":A2_7_1" index="1" speed="13.89" length="20.80" shape="1.60,389.60 1.60,410.40"/>
    </edge>
    <edge id=":A3_0" function="internal">
        <lane id=":A3_0_0" index="0" speed="13.89" length="20.80" shape="-4.80,610.40 -4.80,589.60"/>
        <lane id=":A3_0_1" index="1" speed="13.89" length="20.80" shape="-1.60,610.40 -1.60,589.60"/>
    </edge>
    <edge id=":A3_2" function="internal">
        <lane id=":A3_2_0" index="0" speed="9.26" length="5.01" shape="-1.60,610.40 -0.89,605.44"/>
    </edge>
    <edge id=":A3_9" function="internal">
        <lane id=":A3_9_0" index="0" speed="9.26" length="14.34" shape="-0.89,605.44 -0.85,605.15 1.40,601.40 5.15,599.15 10.40,598.40"/>
    </edge>
    <edge id=":A3_3" function="internal">
        <lane id=":A3_3_0" index="0" speed="6.51" length="9.03" shape="10.40,604.80 7.95,605.15 6.20,606.20 5.15,607.95 4.80,610.40"/>
        <lane id=":A3_3_1" index="1" speed="8.00" length="14.19" shape="10.40,601.60 6.55,602.15 3.80,603.80 2.15,606.55 1.60,610.40"/>
    </edge>
    <edge id=":A3_5" function="internal">
        <lane id=":A3_5_0" index="0" speed="9.26" length="19.35" shape="10.40,601.60 5.15,600.85 1.40,598.60 -0.85,594.85 -1.60,589.60"/>
    </edge>
    <edge id=":A3_6" function="internal">
        <lane id=":A3_6_0" index="0" speed="6.51" length="9.03" shape="4.80,589.60 5.15,592.05 6.20,593.80 7.95,594.85 10.40,595.20"/>
    </edge>
    <edge id=":A3_7" function="internal">
        <lane id=":A3_7_0" index="0" speed="13.89" length="20.80" shape="4.80,589.60 4.80,610.40"/>
        <lane id=":A3_7_1" index="1" speed="13.89" length="20.80" shape="1.60,589.60 1.60,610.40"/>
    </edge>
    <edge id=":A4_0" function="internal">
        <lane id=":A4_0_0" index="0" speed="8.96" length="18.06" shape="6.40,804.80 1.50,804.10 -2.00,802.00 -4.10,798.50 -4.80,793.60"/>
        <lane id=":A4_0_1" index="1" speed="7.66" length="12.90" shape="6.40,801.60 2.90,801.10 0.40,799.60 -1.10,797.10 -1.60,793.60"/>
    </edge>
    <edge id=":A4_2" function="internal">
        <lane id=":A4_2_0" index="0" speed="3.90" length="2.58" shape="4.80,793.60 4.90,794.30 5.20,794.80 5.70,795.10 6.40,795.20"/>
        <lane id=":A4_2_1" index="1" speed="6.08" length="7.74" shape="1.60,793.60 1.90,795.70 2.80,797.20 4.30,798.10 6.40,798.40"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" speed="6.51" length="9.03" shape="195.20,10.40 194.85,7.95 193.80,6.20 192.05,5.15 189.60,4.80"/>
        <lane id=":B0_0_1" index="1" speed="8.00" length="14.19" shape="198.40,10.40 197.85,6.55 196.20,3.80 193.45,2.15 189.60,1.60"/>
    </edge>
    <edge id=":B0_2" function="internal">
        <lane id=":B0_2_0" index="0" speed="9.26" length="19.35" shape="198.40,10.40 199.15,5.15 201.40,1.40 205.15,-0.85 210.40,-1.60"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" speed="6.51" length="9.03" shape="210.40,4.80 207.95,5.15 206.20,6.20 205.15,7.95 204.80,10.40"/>
    </edge>
    <edge id=":B0_4" function="internal">
        <lane id=":B0_4_0" index="0" speed="13.89" length="20.80" shape="210.40,4.80 189.60,4.80"/>
        <lane id=":B0_4_1" index="1" speed="13.89" length="20.80" shape="210.40,1.60 189.60,1.60"/>
    </edge>
    <edge id=":B0_6" function="internal">
        <lane id=":B0_6_0" index="0" speed="13.89" length="20.80" shape="189.60,-4.80 210.40,-4.80"/>
        <lane id=":B0_6_1" index="1" speed="13.89" length="20.80" shape="189.60,-1.60 210.40,-1.60"/>
    </edge>
    <edge id=":B0_8" function="internal">
        <lane id=":B0_8_0" index="0" speed="9.26" length="5.01" shape="189.60,-1.60 194.56,-0.89"/>
    </edge>
    <edge id=":B0_9" function="internal">
        <lane id=":B0_9_0" index="0" speed="9.26" length="14.34" shape="194.56,-0.89 194.85,-0.85 198.60,1.40 200.85,5.15 201.60,10.40"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="6.51" length="9.03" shape="195.20,210.40 194.85,207.95 193.80,206.20 192.05,205.15 189.60,204.80"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="13.89" length="20.80" shape="195.20,210.40 195.20,189.60"/>
        <lane id=":B1_1_1" index="1" speed="13.89" length="20.80" shape="198.40,210.40 198.40,189.60"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="9.26" length="5.01" shape="198.40,210.40 199.11,205.44"/>
    </edge>
    <edge id=":B1_16" function="internal">
        <lane id=":B1_16_0" index="0" speed="9.26" length="14.34" shape="199.11,205.44 199.15,205.15 201.40,201.40 205.15,199.15 210.40,198.40"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="6.51" length="9.03" shape="210.40,204.80 207.95,205.15 206.20,206.20 205.15,207.95 204.80,210.40"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="13.89" length="20.80" shape="210.40,204.80 189.60,204.80"/>
        <lane id=":B1_5_1" index="1" speed="13.89" length="20.80" shape="210.40,201.60 189.60,201.60"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" speed="9.26" length="5.01" shape="210.40,201.60 205.44,200.89"/>
    </edge>
    <edge id=":B1_17" function="internal">
        <lane id=":B1_17_0" index="0" speed="9.26" length="14.34" shape="205.44,200.89 205.15,200.85 201.40,198.60 199.15,194.85 198.40,189.60"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="6.51" length="9.03" shape="204.80,189.60 205.15,192.05 206.20,193.80 207.95,194.85 210.40,195.20"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" speed="13.89" length="20.80" shape="204.80,189.60 204.80,210.40"/>
        <lane id=":B1_9_1" index="1" speed="13.89" length="20.80" shape="201.60,189.60 201.60,210.40"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" speed="9.26" length="5.01" shape="201.60,189.60 200.89,194.56"/>
    </edge>
    <edge id=":B1_18" function="internal">
        <lane id=":B1_18_0" index="0" speed="9.26" length="14.34" shape="200.89,194.56 200.85,194.85 198.60,198.60 194.85,200.85 189.60,201.60"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" speed="6.51" length="9.03" shape="189.60,195.20 192.05,194.85 193.80,193.80 194.85,192.05 195.20,189.60"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" speed="13.89" length="20.80" shape="189.60,195.20 210.40,195.20"/>
        <lane id=":B1_13_1" index="1" speed="13.89" length="20.80" shape="189.60,198.40 210.40,198.40"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" speed="9.26" length="5.01" shape="189.60,198.40 194.56,199.11"/>
    </edge>
    <edge id=":B1_19" function="internal">
        <lane id=":B1_19_0" index="0" speed="9.26" length="14.34" shape="194.56,199.11 194.85,199.15 198.60,201.40 200.85,205.15 201.60,210.40"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="6.51" length="9.03" shape="195.20,410.40 194.85,407.95 193.80,406.20 192.05,405.15 189.60,404.80"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="13.89" length="20.80" shape="195.20,410.40 195.20,389.60"/>
        <lane id=":B2_1_1" index="1" speed="13.89" length="20.80" shape="198.40,410.40 198.40,389.60"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="9.26" length="5.01" shape="198.40,410.40 199.11,405.44"/>
    </edge>
    <edge id=":B2_16" function="internal">
        <lane id=":B2_16_0" index="0" speed="9.26" length="14.34" shape="199.11,405.44 199.15,405.15 201.40,401.40 205.15,399.15 210.40,398.40"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="6.51" length="9.03" shape="210.40,404.80 207.95,405.15 206.20,406.20 205.15,407.95 204.80,410.40"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="13.89" length="20.80" shape="210.40,404.80 189.60,404.80"/>
        <lane id=":B2_5_1" index="1" speed="13.89" length="20.80" shape="210.40,401.60 189.60,401.60"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" speed="9.26" length="5.01" shape="210.40,401.60 205.44,400.89"/>
    </edge>
    <edge id=":B2_17" function="internal">
        <lane id=":B2_17_0" index="0" speed="9.26" length="14.34" shape="205.44,400.89 205.15,400.85 201.40,398.60 199.15,394.85 198.40,389.60"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="6.51" length="9.03" shape="204.80,389.60 205.15,392.05 206.20,393.80 207.95,394.85 210.40,395.20"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" speed="13.89" length="20.80" shape="204.80,389.60 204.80,410.40"/>
        <lane id=":B2_9_1" index="1" speed="13.89" length="20.80" shape="201.60,389.60 201.60,410.40"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" speed="9.26" length="5.01" shape="201.60,389.60 200.89,394.56"/>
    </edge>
    <edge id=":B2_18" function="internal">
        <lane id=":B2_18_0" index="0" speed="9.26" length="14.34" shape="200.89,394.56 200.85,394.85 198.60,398.60 194.85,400.85 189.60,401.60"/>
    </edge>
    <edge id=":B2_12" function="internal">
        <lane id=":B2_12_0" index="0" speed="6.51" length="9.03" shape="189.60,395.20 192.05,394.85 193.80,393.80 194.85,392.05 195.20,389.60"/>
    </edge>
    <edge id=":B2_13" function="internal">
        <lane id=":B2_13_0" index="0" speed="13.89" length="20.80" shape="189.60,395.20 210.40,395.20"/>
        <lane id=":B2_13_1" index="1" speed="13.89" length="20.80" shape="189.60,398.40 210.40,398.40"/>
    </edge>
    <edge id=":B2_15" function="internal">
        <lane id=":B2_15_0" index="0" speed="9.26" length="5.01" shape="189.60,398.40 194.56,399.11"/>
    </edge>
    <edge id=":B2_19" function="internal">
        <lane id=":B2_19_0" index="0" speed="9.26" length="14.34" shape="194.56,399.11 194.85,399.15 198.60,401.40 200.85,405.15 201.60,410.40"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="6.51" length="9.03" shape="195.20,610.40 194.85,607.95 193.80,606.20 192.05,605.15 189.60,604.80"/>
    </edge>
    <edge id=":B3_1" function="internal">
        <lane id=":B3_1_0" index="0" speed="13.89" length="20.80" shape="195.20,610.40 195.20,589.60"/>
        <lane id=":B3_1_1" index="1" speed="13.89" length="20.80" shape="198.40,610.40 198.40,589.60"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" speed="9.26" length="5.01" shape="198.40,610.40 199.11,605.44"/>
    </edge>
    <edge id=":B3_16" function="internal">
        <lane id=":B3_16_0" index="0" speed="9.26" length="14.34" shape="199.11,605.44 199.15,605.15 201.40,601.40 205.15,599.15 210.40,598.40"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" speed="6.51" length="9.03" shape="210.40,604.80 207.95,605.15 206.20,606.20 205.15,607.95 204.80,610.40"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" speed="13.89" length="20.80" shape="210.40,604.80 189.60,604.80"/>
        <lane id=":B3_5_1" index="1" speed="13.89" length="20.80" shape="210.40,601.60 189.60,601.60"/>
    </edge>
    <edge id=":B3_7" function="internal">
        <lane id=":B3_7_0" index="0" speed="9.26" length="5.01" shape="210.40,601.60 205.44,600.89"/>
    </edge>
    <edge id=":B3_17" function="internal">
        <lane id=":B3_17_0" index="0" speed="9.26" length="14.34" shape="205.44,600.89 205.15,600.85 201.40,598.60 199.15,594.85 198.40,589.60"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" speed="6.51" length="9.03" shape="204.80,589.60 205.15,592.05 206.20,593.80 207.95,594.85 210.40,595.20"/>
    </edge>
    <edge id=":B3_9" function="internal">
        <lane id=":B3_9_0" index="0" speed="13.89" length="20.80" shape="204.80,589.60 204.80,610.40"/>
        <lane id=":B3_9_1" index="1" speed="13.89" length="20.80" shape="201.60,589.60 201.60,610.40"/>
    </edge>
    <edge id=":B3_11" function="internal">
        <lane id=":B3_11_0" index="0" speed="9.26" length="5.01" shape="201.60,589.60 200.89,594.56"/>
    </edge>
    <edge id=":B3_18" function="internal">
        <lane id=":B3_18_0" index="0" speed="9.26" length="14.34" shape="200.89,594.56 200.85,594.85 198.60,598.60 194.85,600.85 189.60,601.60"/>
    </edge>
    <edge id=":B3_12" function="internal">
        <lane id=":B3_12_0" index="0" speed="6.51" length="9.03" shape="189.60,595.20 192.05,594.85 193.80,593.80 194.85,592.05 195.20,589.60"/>
    </edge>
    <edge id=":B3_13" function="internal">
        <lane id=":B3_13_0" index="0" speed="13.89" length="20.80" shape="189.60,595.20 210.40,595.20"/>
        <lane id=":B3_13_1" index="1" speed="13.89" length="20.80" shape="189.60,598.40 210.40,598.40"/>
    </edge>
    <edge id=":B3_15" function="internal">
        <lane id=":B3_15_0" index="0" speed="9.26" length="5.01" shape="189.60,598.40 194.56,599.11"/>
    </edge>
    <edge id=":B3_19" function="internal">
        <lane id=":B3_19_0" index="0" speed="9.26" length="14.34" shape="194.56,599.11 194.85,599.15 198.60,601.40 200.85,605.15 201.60,610.40"/>
    </edge>
    <edge id=":B4_0" function="internal">
        <lane id=":B4_0_0" index="0" speed="13.89" length="20.80" shape="210.40,804.80 189.60,804.80"/>
        <lane id=":B4_0_1" index="1" speed="13.89" length="20.80" shape="210.40,801.60 189.60,801.60"/>
    </edge>
    <edge id=":B4_2" function="internal">
        <lane id=":B4_2_0" index="0" speed="9.26" length="5.01" shape="210.40,801.60 205.44,800.89"/>
    </edge>
    <edge id=":B4_9" function="internal">
        <lane id=":B4_9_0" index="0" speed="9.26" length="14.34" shape="205.44,800.89 205.15,800.85 201.40,798.60 199.15,794.85 198.40,789.60"/>
    </edge>
    <edge id=":B4_3" function="internal">
        <lane id=":B4_3_0" index="0" speed="6.51" length="9.03" shape="204.80,789.60 205.15,792.05 206.20,793.80 207.95,794.85 210.40,795.20"/>
        <lane id=":B4_3_1" index="1" speed="8.00" length="14.19" shape="201.60,789.60 202.15,793.45 203.80,796.20 206.55,797.85 210.40,798.40"/>
    </edge>
    <edge id=":B4_5" function="internal">
        <lane id=":B4_5_0" index="0" speed="9.26" length="19.35" shape="201.60,789.60 200.85,794.85 198.60,798.60 194.85,800.85 189.60,801.60"/>
    </edge>
    <edge id=":B4_6" function="internal">
        <lane id=":B4_6_0" index="0" speed="6.51" length="9.03" shape="189.60,795.20 192.05,794.85 193.80,793.80 194.85,792.05 195.20,789.60"/>
    </edge>
    <edge id=":B4_7" function="internal">
        <lane id=":B4_7_0" index="0" speed="13.89" length="20.80" shape="189.60,795.20 210.40,795.20"/>
        <lane id=":B4_7_1" index="1" speed="13.89" length="20.80" shape="189.60,798.40 210.40,798.40"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" speed="6.51" length="9.03" shape="395.20,10.40 394.85,7.95 393.80,6.20 392.05,5.15 389.60,4.80"/>
        <lane id=":C0_0_1" index="1" speed="8.00" length="14.19" shape="398.40,10.40 397.85,6.55 396.20,3.80 393.45,2.15 389.60,1.60"/>
    </edge>
    <edge id=":C0_2" function="internal">
        <lane id=":C0_2_0" index="0" speed="9.26" length="19.35" shape="398.40,10.40 399.15,5.15 401.40,1.40 405.15,-0.85 410.40,-1.60"/>
    </edge>
    <edge id=":C0_3" function="internal">
        <lane id=":C0_3_0" index="0" speed="6.51" length="9.03" shape="410.40,4.80 407.95,5.15 406.20,6.20 405.15,7.95 404.80,10.40"/>
    </edge>
    <edge id=":C0_4" function="internal">
        <lane id=":C0_4_0" index="0" speed="13.89" length="20.80" shape="410.40,4.80 389.60,4.80"/>
        <lane id=":C0_4_1" index="1" speed="13.89" length="20.80" shape="410.40,1.60 389.60,1.60"/>
    </edge>
    <edge id=":C0_6" function="internal">
        <lane id=":C0_6_0" index="0" speed="13.89" length="20.80" shape="389.60,-4.80 410.40,-4.80"/>
        <lane id=":C0_6_1" index="1" speed="13.89" length="20.80" shape="389.60,-1.60 410.40,-1.60"/>
    </edge>
    <edge id=":C0_8" function="internal">
        <lane id=":C0_8_0" index="0" speed="9.26" length="5.01" shape="389.60,-1.60 394.56,-0.89"/>
    </edge>
    <edge id=":C0_9" function="internal">
        <lane id=":C0_9_0" index="0" speed="9.26" length="14.34" shape="394.56,-0.89 394.85,-0.85 398.60,1.40 400.85,5.15 401.60,10.40"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="6.51" length="9.03" shape="395.20,210.40 394.85,207.95 393.80,206.20 392.05,205.15 389.60,204.80"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" speed="13.89" length="20.80" shape="395.20,210.40 395.20,189.60"/>
        <lane id=":C1_1_1" index="1" speed="13.89" length="20.80" shape="398.40,210.40 398.40,189.60"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" speed="9.26" length="5.01" shape="398.40,210.40 399.11,205.44"/>
    </edge>
    <edge id=":C1_16" function="internal">
        <lane id=":C1_16_0" index="0" speed="9.26" length="14.34" shape="399.11,205.44 399.15,205.15 401.40,201.40 405.15,199.15 410.40,198.40"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" speed="6.51" length="9.03" shape="410.40,204.80 407.95,205.15 406.20,206.20 405.15,207.95 404.80,210.40"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" speed="13.89" length="20.80" shape="410.40,204.80 389.60,204.80"/>
        <lane id=":C1_5_1" index="1" speed="13.89" length="20.80" shape="410.40,201.60 389.60,201.60"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" speed="9.26" length="5.01" shape="410.40,201.60 405.44,200.89"/>
    </edge>
    <edge id=":C1_17" function="internal">
        <lane id=":C1_17_0" index="0" speed="9.26" length="14.34" shape="405.44,200.89 405.15,200.85 401.40,198.60 399.15,194.85 398.40,189.60"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" speed="6.51" length="9.03" shape="404.80,189.60 405.15,192.05 406.20,193.80 407.95,194.85 410.40,195.20"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" speed="13.89" length="20.80" shape="404.80,189.60 404.80,210.40"/>
        <lane id=":C1_9_1" index="1" speed="13.89" length="20.80" shape="401.60,189.60 401.60,210.40"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" speed="9.26" length="5.01" shape="401.60,189.60 400.89,194.56"/>
    </edge>
    <edge id=":C1_18" function="internal">
        <lane id=":C1_18_0" index="0" speed="9.26" length="14.34" shape="400.89,194.56 400.85,194.85 398.60,198.60 394.85,200.85 389.60,201.60"/>
    </edge>
    <edge id=":C1_12" function="internal">
        <lane id=":C1_12_0" index="0" speed="6.51" length="9.03" shape="389.60,195.20 392.05,194.85 393.80,193.80 394.85,192.05 395.20,189.60"/>
    </edge>
    <edge id=":C1_13" function="internal">
        <lane id=":C1_13_0" index="0" speed="13.89" length="20.80" shape="389.60,195.20 410.40,195.20"/>
        <lane id=":C1_13_1" index="1" speed="13.89" length="20.80" shape="389.60,198.40 410.40,198.40"/>
    </edge>
    <edge id=":C1_15" function="internal">
        <lane id=":C1_15_0" index="0" speed="9.26" length="5.01" shape="389.60,198.40 394.56,199.11"/>
    </edge>
    <edge id=":C1_19" function="internal">
        <lane id=":C1_19_0" index="0" speed="9.26" length="14.34" shape="394.56,199.11 394.85,199.15 398.60,201.40 400.85,205.15 401.60,210.40"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" speed="6.51" length="9.03" shape="395.20,410.40 394.85,407.95 393.80,406.20 392.05,405.15 389.60,404.80"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" speed="13.89" length="20.80" shape="395.20,410.40 395.20,389.60"/>
        <lane id=":C2_1_1" index="1" speed="13.89" length="20.80" shape="398.40,410.40 398.40,389.60"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" speed="9.26" length="5.01" shape="398.40,410.40 399.11,405.44"/>
    </edge>
    <edge id=":C2_16" function="internal">
        <lane id=":C2_16_0" index="0" speed="9.26" length="14.34" shape="399.11,405.44 399.15,405.15 401.40,401.40 405.15,399.15 410.40,398.40"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" speed="6.51" length="9.03" shape="410.40,404.80 407.95,405.15 406.20,406.20 405.15,407.95 404.80,410.40"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" speed="13.89" length="20.80" shape="410.40,404.80 389.60,404.80"/>
        <lane id=":C2_5_1" index="1" speed="13.89" length="20.80" shape="410.40,401.60 389.60,401.60"/>
    </edge>
    <edge id=":C2_7" function="internal">
        <lane id=":C2_7_0" index="0" speed="9.26" length="5.01" shape="410.40,401.60 405.44,400.89"/>
    </edge>
    <edge id=":C2_17" function="internal">
        <lane id=":C2_17_0" index="0" speed="9.26" length="14.34" shape="405.44,400.89 405.15,400.85 401.40,398.60 399.15,394.85 398.40,389.60"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" speed="6.51" length="9.03" shape="404.80,389.60 405.15,392.05 406.20,393.80 407.95,394.85 410.40,395.20"/>
    </edge>
    <edge id=":C2_9" function="internal">
        <lane id=":C2_9_0" index="0" speed="13.89" length="20.80" shape="404.80,389.60 404.80,410.40"/>
        <lane id=":C2_9_1" index="1" speed="13.89" length="20.80" shape="401.60,389.60 401.60,410.40"/>
    </edge>
    <edge id=":C2_11" function="internal">
        <lane id=":C2_11_0" index="0" speed="9.26" length="5.01" shape="401.60,389.60 400.89,394.56"/>
    </edge>
    <edge id=":C2_18" function="internal">
        <lane id=":C2_18_0" index="0" speed="9.26" length="14.34" shape="400.89,394.56 400.85,394.85 398.60,398.60 394.85,400.85 389.60,401.60"/>
    </edge>
    <edge id=":C2_12" function="internal">
        <lane id=":C2_12_0" index="0" speed="6.51" length="9.03" shape="389.60,395.20 392.05,394.85 393.80,393.80 394.85,392.05 395.20,389.60"/>
    </edge>
    <edge id=":C2_13" function="internal">
        <lane id=":C2_13_0" index="0" speed="13.89" length="20.80" shape="389.60,395.20 410.40,395.20"/>
        <lane id=":C2_13_1" index="1" speed="13.89" length="20.80" shape="389.60,398.40 410.40,398.40"/>
    </edge>
    <edge id=":C2_15" function="internal">
        <lane id=":C2_15_0" index="0" speed="9.26" length="5.01" shape="389.60,398.40 394.56,399.11"/>
    </edge>
    <edge id=":C2_19" function="internal">
        <lane id=":C2_19_0" index="0" speed="9.26" length="14.34" shape="394.56,399.11 394.85,399.15 398.60,401.40 400.85,405.15 401.60,410.40"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" speed="6.51" length="9.03" shape="395.20,610.40 394.85,607.95 393.80,606.20 392.05,605.15 389.60,604.80"/>
    </edge>
    <edge id=":C3_1" function="internal">
        <lane id=":C3_1_0" index="0" speed="13.89" length="20.80" shape="395.20,610.40 395.20,589.60"/>
        <lane id=":C3_1_1" index="1" speed="13.89" length="20.80" shape="398.40,610.40 398.40,589.60"/>
    </edge>
    <edge id=":C3_3" function="internal">
        <lane id=":C3_3_0" index="0" speed="9.26" length="5.01" shape="398.40,610.40 399.11,605.44"/>
    </edge>
    <edge id=":C3_16" function="internal">
        <lane id=":C3_16_0" index="0" speed="9.26" length="14.34" shape="399.11,605.44 399.15,605.15 401.40,601.40 405.15,599.15 410.40,598.40"/>
    </edge>
    <edge id=":C3_4" function="internal">
        <lane id=":C3_4_0" index="0" speed="6.51" length="9.03" shape="410.40,604.80 407.95,605.15 406.20,606.20 405.15,607.95 404.80,610.40"/>
    </edge>
    <edge id=":C3_5" function="internal">
        <lane id=":C3_5_0" index="0" speed="13.89" length="20.80" shape="410.40,604.80 389.60,604.80"/>
        <lane id=":C3_5_1" index="1" speed="13.89" length="20.80" shape="410.40,601.60 389.60,601.60"/>
    </edge>
    <edge id=":C3_7" function="internal">
        <lane id=":C3_7_0" index="0" speed="9.26" length="5.01" shape="410.40,601.60 405.44,600.89"/>
    </edge>
    <edge id=":C3_17" function="internal">
        <lane id=":C3_17_0" index="0" speed="9.26" length="14.34" shape="405.44,600.89 405.15,600.85 401.40,598.60 399.15,594.85 398.40,589.60"/>
    </edge>
    <edge id=":C3_8" function="internal">
        <lane id=":C3_8_0" index="0" speed="6.51" length="9.03" shape="404.80,589.60 405.15,592.05 406.20,593.80 407.95,594.85 410.40,595.20"/>
    </edge>
    <edge id=":C3_9" function="internal">
        <lane id=":C3_9_0" index="0" speed="13.89" length="20.80" shape="404.80,589.60 404.80,610.40"/>
        <lane id=":C3_9_1" index="1" speed="13.89" length="20.80" shape="401.60,589.60 401.60,610.40"/>
    </edge>
    <edge id=":C3_11" function="internal">
        <lane id=":C3_11_0" index="0" speed="9.26" length="5.01" shape="401.60,589.60 400.89,594.56"/>
    </edge>
    <edge id=":C3_18" function="internal">
        <lane id=":C3_18_0" index="0" speed="9.26" length="14.34" shape="400.89,594.56 400.85,594.85 398.60,598.60 394.85,600.85 389.60,601.60"/>
    </edge>
    <edge id=":C3_12" function="internal">
        <lane id=":C3_12_0" index="0" speed="6.51" length="9.03" shape="389.60,595.20 392.05,594.85 393.80,593.80 394.85,592.05 395.20,589.60"/>
    </edge>
    <edge id=":C3_13" function="internal">
        <lane id=":C3_13_0" index="0" speed="13.89" length="20.80" shape="389.60,595.20 410.40,595.20"/>
        <lane id=":C3_13_1" index="1" speed="13.89" length="20.80" shape="389.60,598.40 410.40,598.40"/>
    </edge>
    <edge id=":C3_15" function="internal">
        <lane id=":C3_15_0" index="0" speed="9.26" length="5.01" shape="389.60,598.40 394.56,599.11"/>
    </edge>
    <edge id=":C3_19" function="internal">
        <lane id=":C3_19_0" index="0" speed="9.26" length="14.34" shape="394.56,599.11 394.85,599.15 398.60,601.40 400.85,605.15 401.60,610.40"/>
    </edge>
    <edge id=":C4_0" function="internal">
        <lane id=":C4_0_0" index="0" speed="13.89" length="20.80" shape="410.40,804.80 389.60,804.80"/>
        <lane id=":C4_0_1" index="1" speed="13.89" length="20.80" shape="410.40,801.60 389.60,801.60"/>
    </edge>
    <edge id=":C4_2" function="internal">
        <lane id=":C4_2_0" index="0" speed="9.26" length="5.01" shape="410.40,801.60 405.44,800.89"/>
    </edge>
    <edge id=":C4_9" function="internal">
        <lane id=":C4_9_0" index="0" speed="9.26" length="14.34" shape="405.44,800.89 405.15,800.85 401.40,798.60 399.15,794.85 398.40,789.60"/>
    </edge>
    <edge id=":C4_3" function="internal">
        <lane id=":C4_3_0" index="0" speed="6.51" length="9.03" shape="404.80,789.60 405.15,792.05 406.20,793.80 407.95,794.85 410.40,795.20"/>
        <lane id=":C4_3_1" index="1" speed="8.00" length="14.19" shape="401.60,789.60 402.15,793.45 403.80,796.20 406.55,797.85 410.40,798.40"/>
    </edge>
    <edge id=":C4_5" function="internal">
        <lane id=":C4_5_0" index="0" speed="9.26" length="19.35" shape="401.60,789.60 400.85,794.85 398.60,798.60 394.85,800.85 389.60,801.60"/>
    </edge>
    <edge id=":C4_6" function="internal">
        <lane id=":C4_6_0" index="0" speed="6.51" length="9.03" shape="389.60,795.20 392.05,794.85 393.80,793.80 394.85,792.05 395.20,789.60"/>
    </edge>
    <edge id=":C4_7" function="internal">
        <lane id=":C4_7_0" index="0" speed="13.89" length="20.80" shape="389.60,795.20 410.40,795.20"/>
        <lane id=":C4_7_1" index="1" speed="13.89" length="20.80" shape="389.60,798.40 410.40,798.40"/>
    </edge>
    <edge id=":D0_0" function="internal">
        <lane id=":D0_0_0" index="0" speed="6.51" length="9.03" shape="595.20,10.40 594.85,7.95 593.80,6.20 592.05,5.15 589.60,4.80"/>
        <lane id=":D0_0_1" index="1" speed="8.00" length="14.19" shape="598.40,10.40 597.85,6.55 596.20,3.80 593.45,2.15 589.60,1.60"/>
    </edge>
    <edge id=":D0_2" function="internal">
        <lane id=":D0_2_0" index="0" speed="9.26" length="19.35" shape="598.40,10.40 599.15,5.15 601.40,1.40 605.15,-0.85 610.40,-1.60"/>
    </edge>
    <edge id=":D0_3" function="internal">
        <lane id=":D0_3_0" index="0" speed="6.51" length="9.03" shape="610.40,4.80 607.95,5.15 606.20,6.20 605.15,7.95 604.80,10.40"/>
    </edge>
    <edge id=":D0_4" function="internal">
        <lane id=":D0_4_0" index="0" speed="13.89" length="20.80" shape="610.40,4.80 589.60,4.80"/>
        <lane id=":D0_4_1" index="1" speed="13.89" length="20.80" shape="610.40,1.60 589.60,1.60"/>
    </edge>
    <edge id=":D0_6" function="internal">
        <lane id=":D0_6_0" index="0" speed="13.89" length="20.80" shape="589.60,-4.80 610.40,-4.80"/>
        <lane id=":D0_6_1" index="1" speed="13.89" length="20.80" shape="589.60,-1.60 610.40,-1.60"/>
    </edge>
    <edge id=":D0_8" function="internal">
        <lane id=":D0_8_0" index="0" speed="9.26" length="5.01" shape="589.60,-1.60 594.56,-0.89"/>
    </edge>
    <edge id=":D0_9" function="internal">
        <lane id=":D0_9_0" index="0" speed="9.26" length="14.34" shape="594.56,-0.89 594.85,-0.85 598.60,1.40 600.85,5.15 601.60,10.40"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" speed="6.51" length="9.03" shape="595.20,210.40 594.85,207.95 593.80,206.20 592.05,205.15 589.60,204.80"/>
    </edge>
    <edge id=":D1_1" function="internal">
        <lane id=":D1_1_0" index="0" speed="13.89" length="20.80" shape="595.20,210.40 595.20,189.60"/>
        <lane id=":D1_1_1" index="1" speed="13.89" length="20.80" shape="598.40,210.40 598.40,189.60"/>
    </edge>
    <edge id=":D1_3" function="internal">
        <lane id=":D1_3_0" index="0" speed="9.26" length="5.01" shape="598.40,210.40 599.11,205.44"/>
    </edge>
    <edge id=":D1_16" function="internal">
        <lane id=":D1_16_0" index="0" speed="9.26" length="14.34" shape="599.11,205.44 599.15,205.15 601.40,201.40 605.15,199.15 610.40,198.40"/>
    </edge>
    <edge id=":D1_4" function="internal">
        <lane id=":D1_4_0" index="0" speed="6.51" length="9.03" shape="610.40,204.80 607.95,205.15 606.20,206.20 605.15,207.95 604.80,210.40"/>
    </edge>
    <edge id=":D1_5" function="internal">
        <lane id=":D1_5_0" index="0" speed="13.89" length="20.80" shape="610.40,204.80 589.60,204.80"/>
        <lane id=":D1_5_1" index="1" speed="13.89" length="20.80" shape="610.40,201.60 589.60,201.60"/>
    </edge>
    <edge id=":D1_7" function="internal">
        <lane id=":D1_7_0" index="0" speed="9.26" length="5.01" shape="610.40,201.60 605.44,200.89"/>
    </edge>
    <edge id=":D1_17" function="internal">
        <lane id=":D1_17_0" index="0" speed="9.26" length="14.34" shape="605.44,200.89 605.15,200.85 601.40,198.60 599.15,194.85 598.40,189.60"/>
    </edge>
    <edge id=":D1_8" function="internal">
        <lane id=":D1_8_0" index="0" speed="6.51" length="9.03" shape="604.80,189.60 605.15,192.05 606.20,193.80 607.95,194.85 610.40,195.20"/>
    </edge>
    <edge id=":D1_9" function="internal">
        <lane id=":D1_9_0" index="0" speed="13.89" length="20.80" shape="604.80,189.60 604.80,210.40"/>
        <lane id=":D1_9_1" index="1" speed="13.89" length="20.80" shape="601.60,189.60 601.60,210.40"/>
    </edge>
    <edge id=":D1_11" function="internal">
        <lane id=":D1_11_0" index="0" speed="9.26" length="5.01" shape="601.60,189.60 600.89,194.56"/>
    </edge>
    <edge id=":D1_18" function="internal">
        <lane id=":D1_18_0" index="0" speed="9.26" length="14.34" shape="600.89,194.56 600.85,194.85 598.60,198.60 594.85,200.85 589.60,201.60"/>
    </edge>
    <edge id=":D1_12" function="internal">
        <lane id=":D1_12_0" index="0" speed="6.51" length="9.03" shape="589.60,195.20 592.05,194.85 593.80,193.80 594.85,192.05 595.20,189.60"/>
    </edge>
    <edge id=":D1_13" function="internal">
        <lane id=":D1_13_0" index="0" speed="13.89" length="20.80" shape="589.60,195.20 610.40,195.20"/>
        <lane id=":D1_13_1" index="1" speed="13.89" length="20.80" shape="589.60,198.40 610.40,198.40"/>
    </edge>
    <edge id=":D1_15" function="internal">
        <lane id=":D1_15_0" index="0" speed="9.26" length="5.01" shape="589.60,198.40 594.56,199.11"/>
    </edge>
    <edge id=":D1_19" function="internal">
        <lane id=":D1_19_0" index="0" speed="9.26" length="14.34" shape="594.56,199.11 594.85,199.15 598.60,201.40 600.85,205.15 601.60,210.40"/>
    </edge>
    <edge id=":D2_0" function="internal">
        <lane id=":D2_0_0" index="0" speed="6.51" length="9.03" shape="595.20,410.40 594.85,407.95 593.80,406.20 592.05,405.15 589.60,404.80"/>
    </edge>
    <edge id=":D2_1" function="internal">
        <lane id=":D2_1_0" index="0" speed="13.89" length="20.80" shape="595.20,410.40 595.20,389.60"/>
        <lane id=":D2_1_1" index="1" speed="13.89" length="20.80" shape="598.40,410.40 598.40,389.60"/>
    </edge>
    <edge id=":D2_3" function="internal">
        <lane id=":D2_3_0" index="0" speed="9.26" length="5.01" shape="598.40,410.40 599.11,405.44"/>
    </edge>
    <edge id=":D2_16" function="internal">
        <lane id=":D2_16_0" index="0" speed="9.26" length="14.34" shape="599.11,405.44 599.15,405.15 601.40,401.40 605.15,399.15 610.40,398.40"/>
    </edge>
    <edge id=":D2_4" function="internal">
        <lane id=":D2_4_0" index="0" speed="6.51" length="9.03" shape="610.40,404.80 607.95,405.15 606.20,406.20 605.15,407.95 604.80,410.40"/>
    </edge>
    <edge id=":D2_5" function="internal">
        <lane id=":D2_5_0" index="0" speed="13.89" length="20.80" shape="610.40,404.80 589.60,404.80"/>
        <lane id=":D2_5_1" index="1" speed="13.89" length="20.80" shape="610.40,401.60 589.60,401.60"/>
    </edge>
    <edge id=":D2_7" function="internal">
        <lane id=":D2_7_0" index="0" speed="9.26" length="5.01" shape="610.40,401.60 605.44,400.89"/>
    </edge>
    <edge id=":D2_17" function="internal">
        <lane id=":D2_17_0" index="0" speed="9.26" length="14.34" shape="605.44,400.89 605.15,400.85 601.40,398.60 599.15,394.85 598.40,389.60"/>
    </edge>
    <edge id=":D2_8" function="internal">
        <lane id=":D2_8_0" index="0" speed="6.51" length="9.03" shape="604.80,389.60 605.15,392.05 606.20,393.80 607.95,394.85 610.40,395.20"/>
    </edge>
    <edge id=":D2_9" function="internal">
        <lane id=":D2_9_0" index="0" speed="13.89" length="20.80" shape="604.80,389.60 604.80,410.40"/>
        <lane id=":D2_9_1" index="1" speed="13.89" length="20.80" shape="601.60,389.60 601.60,410.40"/>
    </edge>
    <edge id=":D2_11" function="internal">
        <lane id=":D2_11_0" index="0" speed="9.26" length="5.01" shape="601.60,389.60 600.89,394.56"/>
    </edge>
    <edge id=":D2_18" function="internal">
        <lane id=":D2_18_0" index="0" speed="9.26" length="14.34" shape="600.89,394.56 600.85,394.85 598.60,398.60 594.85,400.85 589.60,401.60"/>
    </edge>
    <edge id=":D2_12" function="internal">
        <lane id=":D2_12_0" index="0" speed="6.51" length="9.03" shape="589.60,395.20 592.05,394.85 593.80,393.80 594.85,392.05 595.20,389.60"/>
    </edge>
    <edge id=":D2_13" function="internal">
        <lane id=":D2_13_0" index="0" speed="13.89" length="20.80" shape="589.60,395.20 610.40,395.20"/>
        <lane id=":D2_13_1" index="1" speed="13.89" length="20.80" shape="589.60,398.40 610.40,398.40"/>
    </edge>
    <edge id=":D2_15" function="internal">
        <lane id=":D2_15_0" index="0" speed="9.26" length="5.01" shape="589.60,398.40 594.56,399.11"/>
    </edge>
    <edge id=":D2_19" function="internal">
        <lane id=":D2_19_0" index="0" speed="9.26" length="14.34" shape="594.56,399.11 594.85,399.15 598.60,401.40 600.85,405.15 601.60,410.40"/>
    </edge>
    <edge id=":D3_0" function="internal">
        <lane id=":D3_0_0" index="0" speed="6.51" length="9.03" shape="595.20,610.40 594.85,607.95 593.80,606.20 592.05,605.15 589.60,604.80"/>
    </edge>
    <edge id=":D3_1" function="internal">
        <lane id=":D3_1_0" index="0" speed="13.89" length="20.80" shape="595.20,610.40 595.20,589.60"/>
        <lane id=":D3_1_1" index="1" speed="13.89" length="20.80" shape="598.40,610.40 598.40,589.60"/>
    </edge>
    <edge id=":D3_3" function="internal">
        <lane id=":D3_3_0" index="0" speed="9.26" length="5.01" shape="598.40,610.40 599.11,605.44"/>
    </edge>
    <edge id=":D3_16" function="internal">
        <lane id=":D3_16_0" index="0" speed="9.26" length="14.34" shape="599.11,605.44 599.15,605.15 601.40,601.40 605.15,599.15 610.40,598.40"/>
    </edge>
    <edge id=":D3_4" function="internal">
        <lane id=":D3_4_0" index="0" speed="6.51" length="9.03" shape="610.40,604.80 607.95,605.15 606.20,606.20 605.15,607.95 604.80,610.40"/>
    </edge>
    <edge id=":D3_5" function="internal">
        <lane id=":D3_5_0" index="0" speed="13.89" length="20.80" shape="610.40,604.80 589.60,604.80"/>
        <lane id=":D3_5_1" index="1" speed="13.89" length="20.80" shape="610.40,601.60 589.60,601.60"/>
    </edge>
    <edge id=":D3_7" function="internal">
        <lane id=":D3_7_0" index="0" speed="9.26" length="5.01" shape="610.40,601.60 605.44,600.89"/>
    </edge>
    <edge id=":D3_17" function="internal">
        <lane id=":D3_17_0" index="0" speed="9.26" length="14.34" shape="605.44,600.89 605.15,600.85 601.40,598.60 599.15,594.85 598.40,589.60"/>
    </edge>
    <edge id=":D3_8" function="internal">
        <lane id=":D3_8_0" index="0" speed="6.51" length="9.03" shape="604.80,589.60 605.15,592.05 606.20,593.80 607.95,594.85 610.40,595.20"/>
    </edge>
    <edge id=":D3_9" function="internal">
        <lane id=":D3_9_0" index="0" speed="13.89" length="20.80" shape="604.80,589.60 604.80,610.40"/>
        <lane id=":D3_9_1" index="1" speed="13.89" length="20.80" shape="601.60,589.60 601.60,610.40"/>
    </edge>
    <edge id=":D3_11" function="internal">
        <lane id=":D3_11_0" index="0" speed="9.26" length="5.01" shape="601.60,589.60 600.89,594.56"/>
    </edge>
    <edge id=":D3_18" function="internal">
        <lane id=":D3_18_0" index="0" speed="9.26" length="14.34" shape="600.89,594.56 600.85,594.85 598.60,598.60 594.85,600.85 589.60,601.60"/>
    </edge>
    <edge id=":D3_12" function="internal">
        <lane id=":D3_12_0" index="0" speed="6.51" length="9.03" shape="589.60,595.20 592.05,594.85 593.80,593.80 594.85,592.05 595.20,589.60"/>
    </edge>
    <edge id=":D3_13" function="internal">
        <lane id=":D3_13_0" index="0" speed="13.89" length="20.80" shape="589.60,595.20 610.40,595.20"/>
        <lane id=":D3_13_1" index="1" speed="13.89" length="20.80" shape="589.60,598.40 610.40,598.40"/>
    </edge>
    <edge id=":D3_15" function="internal">
        <lane id=":D3_15_0" index="0" speed="9.26" length="5.01" shape="589.60,598.40 594.56,599.11"/>
    </edge>
    <edge id=":D3_19" function="internal">
        <lane id=":D3_19_0" index="0" speed="9.26" length="14.34" shape="594.56,599.11 594.85,599.15 598.60,601.40 600.85,605.15 601.60,610.40"/>
    </edge>
    <edge id=":D4_0" function="internal">
        <lane id=":D4_0_0" index="0" speed="13.89" length="20.80" shape="610.40,804.80 589.60,804.80"/>
        <lane id=":D4_0_1" index="1" speed="13.89" length="20.80" shape="610.40,801.60 589.60,801.60"/>
    </edge>
    <edge id=":D4_2" function="internal">
        <lane id=":D4_2_0" index="0" speed="9.26" length="5.01" shape="610.40,801.60 605.44,800.89"/>
    </edge>
    <edge id=":D4_9" function="internal">
        <lane id=":D4_9_0" index="0" speed="9.26" length="14.34" shape="605.44,800.89 605.15,800.85 601.40,798.60 599.15,794.85 598.40,789.60"/>
    </edge>
    <edge id=":D4_3" function="internal">
        <lane id=":D4_3_0" index="0" speed="6.51" length="9.03" shape="604.80,789.60 605.15,792.05 606.20,793.80 607.95,794.85 610.40,795.20"/>
        <lane id=":D4_3_1" index="1" speed="8.00" length="14.19" shape="601.60,789.60 602.15,793.45 603.80,796.20 606.55,797.85 610.40,798.40"/>
    </edge>
    <edge id=":D4_5" function="internal">
        <lane id=":D4_5_0" index="0" speed="9.26" length="19.35" shape="601.60,789.60 600.85,794.85 598.60,798.60 594.85,800.85 589.60,801.60"/>
    </edge>
    <edge id=":D4_6" function="internal">
        <lane id=":D4_6_0" index="0" speed="6.51" length="9.03" shape="589.60,795.20 592.05,794.85 593.80,793.80 594.85,792.05 595.20,789.60"/>
    </edge>
    <edge id=":D4_7" function="internal">
        <lane id=":D4_7_0" index="0" speed="13.89" length="20.80" shape="589.60,795.20 610.40,795.20"/>
        <lane id=":D4_7_1" index="1" speed="13.89" length="20.80" shape="589.60,798.40 610.40,798.40"/>
    </edge>
    <edge id=":E0_0" function="internal">
        <lane id=":E0_0_0" index="0" speed="3.90" length="2.58" shape="795.20,6.40 795.10,5.70 794.80,5.20 794.30,4.90 793.60,4.80"/>
        <lane id=":E0_0_1" index="1" speed="6.08" length="7.74" shape="798.40,6.40 798.10,4.30 797.20,2.80 795.70,1.90 793.60,1.60"/>
    </edge>
    <edge id=":E0_2" function="internal">
        <lane id=":E0_2_0" index="0" speed="8.96" length="18.06" shape="793.60,-4.80 798.50,-4.10 802.00,-2.00 804.10,1.50 804.80,6.40"/>
        <lane id=":E0_2_1" index="1" speed="7.66" length="12.90" shape="793.60,-1.60 797.10,-1.10 799.60,0.40 801.10,2.90 801.60,6.40"/>
    </edge>
    <edge id=":E1_0" function="internal">
        <lane id=":E1_0_0" index="0" speed="6.51" length="9.03" shape="795.20,210.40 794.85,207.95 793.80,206.20 792.05,205.15 789.60,204.80"/>
    </edge>
    <edge id=":E1_1" function="internal">
        <lane id=":E1_1_0" index="0" speed="13.89" length="20.80" shape="795.20,210.40 795.20,189.60"/>
        <lane id=":E1_1_1" index="1" speed="13.89" length="20.80" shape="798.40,210.40 798.40,189.60"/>
    </edge>
    <edge id=":E1_3" function="internal">
        <lane id=":E1_3_0" index="0" speed="13.89" length="20.80" shape="804.80,189.60 804.80,210.40"/>
        <lane id=":E1_3_1" index="1" speed="13.89" length="20.80" shape="801.60,189.60 801.60,210.40"/>
    </edge>
    <edge id=":E1_5" function="internal">
        <lane id=":E1_5_0" index="0" speed="9.26" length="5.01" shape="801.60,189.60 800.89,194.56"/>
    </edge>
    <edge id=":E1_9" function="internal">
        <lane id=":E1_9_0" index="0" speed="9.26" length="14.34" shape="800.89,194.56 800.85,194.85 798.60,198.60 794.85,200.85 789.60,201.60"/>
    </edge>
    <edge id=":E1_6" function="internal">
        <lane id=":E1_6_0" index="0" speed="6.51" length="9.03" shape="789.60,195.20 792.05,194.85 793.80,193.80 794.85,192.05 795.20,189.60"/>
        <lane id=":E1_6_1" index="1" speed="8.00" length="14.19" shape="789.60,198.40 793.45,197.85 796.20,196.20 797.85,193.45 798.40,189.60"/>
    </edge>
    <edge id=":E1_8" function="internal">
        <lane id=":E1_8_0" index="0" speed="9.26" length="19.35" shape="789.60,198.40 794.85,199.15 798.60,201.40 800.85,205.15 801.60,210.40"/>
    </edge>
    <edge id=":E2_0" function="internal">
        <lane id=":E2_0_0" index="0" speed="6.51" length="9.03" shape="795.20,410.40 794.85,407.95 793.80,406.20 792.05,405.15 789.60,404.80"/>
    </edge>
    <edge id=":E2_1" function="internal">
        <lane id=":E2_1_0" index="0" speed="13.89" length="20.80" shape="795.20,410.40 795.20,389.60"/>
        <lane id=":E2_1_1" index="1" speed="13.89" length="20.80" shape="798.40,410.40 798.40,389.60"/>
    </edge>
    <edge id=":E2_3" function="internal">
        <lane id=":E2_3_0" index="0" speed="13.89" length="20.80" shape="804.80,389.60 804.80,410.40"/>
        <lane id=":E2_3_1" index="1" speed="13.89" length="20.80" shape="801.60,389.60 801.60,410.40"/>
    </edge>
    <edge id=":E2_5" function="internal">
        <lane id=":E2_5_0" index="0" speed="9.26" length="5.01" shape="801.60,389.60 800.89,394.56"/>
    </edge>
    <edge id=":E2_9" function="internal">
        <lane id=":E2_9_0" index="0" speed="9.26" length="14.34" shape="800.89,394.56 800.85,394.85 798.60,398.60 794.85,400.85 789.60,401.60"/>
    </edge>
    <edge id=":E2_6" function="internal">
        <lane id=":E2_6_0" index="0" speed="6.51" length="9.03" shape="789.60,395.20 792.05,394.85 793.80,393.80 794.85,392.05 795.20,389.60"/>
        <lane id=":E2_6_1" index="1" speed="8.00" length="14.19" shape="789.60,398.40 793.45,397.85 796.20,396.20 797.85,393.45 798.40,389.60"/>
    </edge>
    <edge id=":E2_8" function="internal">
        <lane id=":E2_8_0" index="0" speed="9.26" length="19.35" shape="789.60,398.40 794.85,399.15 798.60,401.40 800.85,405.15 801.60,410.40"/>
    </edge>
    <edge id=":E3_0" function="internal">
        <lane id=":E3_0_0" index="0" speed="6.51" length="9.03" shape="795.20,610.40 794.85,607.95 793.80,606.20 792.05,605.15 789.60,604.80"/>
    </edge>
    <edge id=":E3_1" function="internal">
        <lane id=":E3_1_0" index="0" speed="13.89" length="20.80" shape="795.20,610.40 795.20,589.60"/>
        <lane id=":E3_1_1" index="1" speed="13.89" length="20.80" shape="798.40,610.40 798.40,589.60"/>
    </edge>
    <edge id=":E3_3" function="internal">
        <lane id=":E3_3_0" index="0" speed="13.89" length="20.80" shape="804.80,589.60 804.80,610.40"/>
        <lane id=":E3_3_1" index="1" speed="13.89" length="20.80" shape="801.60,589.60 801.60,610.40"/>
    </edge>
    <edge id=":E3_5" function="internal">
        <lane id=":E3_5_0" index="0" speed="9.26" length="5.01" shape="801.60,589.60 800.89,594.56"/>
    </edge>
    <edge id=":E3_9" function="internal">
        <lane id=":E3_9_0" index="0" speed="9.26" length="14.34" shape="800.89,594.56 800.85,594.85 798.60,598.60 794.85,600.85 789.60,601.60"/>
    </edge>
    <edge id=":E3_6" function="internal">
        <lane id=":E3_6_0" index="0" speed="6.51" length="9.03" shape="789.60,595.20 792.05,594.85 793.80,593.80 794.85,592.05 795.20,589.60"/>
        <lane id=":E3_6_1" index="1" speed="8.00" length="14.19" shape="789.60,598.40 793.45,597.85 796.20,596.20 797.85,593.45 798.40,589.60"/>
    </edge>
    <edge id=":E3_8" function="internal">
        <lane id=":E3_8_0" index="0" speed="9.26" length="19.35" shape="789.60,598.40 794.85,599.15 798.60,601.40 800.85,605.15 801.60,610.40"/>
    </edge>
    <edge id=":E4_0" function="internal">
        <lane id=":E4_0_0" index="0" speed="8.96" length="18.06" shape="804.80,793.60 804.10,798.50 802.00,802.00 798.50,804.10 793.60,804.80"/>
        <lane id=":E4_0_1" index="1" speed="7.66" length="12.90" shape="801.60,793.60 801.10,797.10 799.60,799.60 797.10,801.10 793.60,801.60"/>
    </edge>
    <edge id=":E4_2" function="internal">
        <lane id=":E4_2_0" index="0" speed="3.90" length="2.58" shape="793.60,795.20 794.30,795.10 794.80,794.80 795.10,794.30 795.20,793.60"/>
        <lane id=":E4_2_1" index="1" speed="6.08" length="7.74" shape="793.60,798.40 795.70,798.10 797.20,797.20 798.10,795.70 798.40,793.60"/>
    </edge>

    <edge id="A0A1" from="A0" to="A1" priority="-1">
        <lane id="A0A1_0" index="0" speed="13.89" length="183.20" shape="4.80,6.40 4.80,189.60"/>
        <lane id="A0A1_1" index="1" speed="13.89" length="183.20" shape="1.60,6.40 1.60,189.60"/>
    </edge>
    <edge id="A0B0" from="A0" to="B0" priority="-1">
        <lane id="A0B0_0" index="0" speed="13.89" length="183.20" shape="6.40,-4.80 189.60,-4.80"/>
        <lane id="A0B0_1" index="1" speed="13.89" length="183.20" shape="6.40,-1.60 189.60,-1.60"/>
    </edge>
    <edge id="A1A0" from="A1" to="A0" priority="-1">
        <lane id="A1A0_0" index="0" speed="13.89" length="183.20" shape="-4.80,189.60 -4.80,6.40"/>
        <lane id="A1A0_1" index="1" speed="13.89" length="183.20" shape="-1.60,189.60 -1.60,6.40"/>
    </edge>
    <edge id="A1A2" from="A1" to="A2" priority="-1">
        <lane id="A1A2_0" index="0" speed="13.89" length="179.20" shape="4.80,210.40 4.80,389.60"/>
        <lane id="A1A2_1" index="1" speed="13.89" length="179.20" shape="1.60,210.40 1.60,389.60"/>
    </edge>
    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" speed="13.89" length="179.20" shape="10.40,195.20 189.60,195.20"/>
        <lane id="A1B1_1" index="1" speed="13.89" length="179.20" shape="10.40,198.40 189.60,198.40"/>
    </edge>
    <edge id="A2A1" from="A2" to="A1" priority="-1">
        <lane id="A2A1_0" index="0" speed="13.89" length="179.20" shape="-4.80,389.60 -4.80,210.40"/>
        <lane id="A2A1_1" index="1" speed="13.89" length="179.20" shape="-1.60,389.60 -1.60,210.40"/>
    </edge>
    <edge id="A2A3" from="A2" to="A3" priority="-1">
        <lane id="A2A3_0" index="0" speed="13.89" length="179.20" shape="4.80,410.40 4.80,589.60"/>
        <lane id="A2A3_1" index="1" speed="13.89" length="179.20" shape="1.60,410.40 1.60,589.60"/>
    </edge>
    <edge id="A2B2" from="A2" to="B2" priority="-1">
        <lane id="A2B2_0" index="0" speed="13.89" length="179.20" shape="10.40,395.20 189.60,395.20"/>
        <lane id="A2B2_1" index="1" speed="13.89" length="179.20" shape="10.40,398.40 189.60,398.40"/>
    </edge>
    <edge id="A3A2" from="A3" to="A2" priority="-1">
        <lane id="A3A2_0" index="0" speed="13.89" length="179.20" shape="-4.80,589.60 -4.80,410.40"/>
        <lane id="A3A2_1" index="1" speed="13.89" length="179.20" shape="-1.60,589.60 -1.60,410.40"/>
    </edge>
    <edge id="A3A4" from="A3" to="A4" priority="-1">
        <lane id="A3A4_0" index="0" speed="13.89" length="183.20" shape="4.80,610.40 4.80,793.60"/>
        <lane id="A3A4_1" index="1" speed="13.89" length="183.20" shape="1.60,610.40 1.60,793.60"/>
    </edge>
    <edge id="A3B3" from="A3" to="B3" priority="-1">
        <lane id="A3B3_0" index="0" speed="13.89" length="179.20" shape="10.40,595.20 189.60,595.20"/>
        <lane id="A3B3_1" index="1" speed="13.89" length="179.20" shape="10.40,598.40 189.60,598.40"/>
    </edge>
    <edge id="A4A3" from="A4" to="A3" priority="-1">
        <lane id="A4A3_0" index="0" speed="13.89" length="183.20" shape="-4.80,793.60 -4.80,610.40"/>
        <lane id="A4A3_1" index="1" speed="13.89" length="183.20" shape="-1.60,793.60 -1.60,610.40"/>
    </edge>
    <edge id="A4B4" from="A4" to="B4" priority="-1">
        <lane id="A4B4_0" index="0" speed="13.89" length="183.20" shape="6.40,795.20 189.60,795.20"/>
        <lane id="A4B4_1" index="1" speed="13.89" length="183.20" shape="6.40,798.40 189.60,798.40"/>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="-1">
        <lane id="B0A0_0" index="0" speed="13.89" length="183.20" shape="189.60,4.80 6.40,4.80"/>
        <lane id="B0A0_1" index="1" speed="13.89" length="183.20" shape="189.60,1.60 6.40,1.60"/>
    </edge>
    <edge id="B0B1" from="B0" to="B1" priority="-1">
        <lane id="B0B1_0" index="0" speed="13.89" length="179.20" shape="204.80,10.40 204.80,189.60"/>
        <lane id="B0B1_1" index="1" speed="13.89" length="179.20" shape="201.60,10.40 201.60,189.60"/>
    </edge>
    <edge id="B0C0" from="B0" to="C0" priority="-1">
        <lane id="B0C0_0" index="0" speed="13.89" length="179.20" shape="210.40,-4.80 389.60,-4.80"/>
        <lane id="B0C0_1" index="1" speed="13.89" length="179.20" shape="210.40,-1.60 389.60,-1.60"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="13.89" length="179.20" shape="189.60,204.80 10.40,204.80"/>
        <lane id="B1A1_1" index="1" speed="13.89" length="179.20" shape="189.60,201.60 10.40,201.60"/>
    </edge>
    <edge id="B1B0" from="B1" to="B0" priority="-1">
        <lane id="B1B0_0" index="0" speed="13.89" length="179.20" shape="195.20,189.60 195.20,10.40"/>
        <lane id="B1B0_1" index="1" speed="13.89" length="179.20" shape="198.40,189.60 198.40,10.40"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="13.89" length="179.20" shape="204.80,210.40 204.80,389.60"/>
        <lane id="B1B2_1" index="1" speed="13.89" length="179.20" shape="201.60,210.40 201.60,389.60"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" speed="13.89" length="179.20" shape="210.40,195.20 389.60,195.20"/>
        <lane id="B1C1_1" index="1" speed="13.89" length="179.20" shape="210.40,198.40 389.60,198.40"/>
    </edge>
    <edge id="B2A2" from="B2" to="A2" priority="-1">
        <lane id="B2A2_0" index="0" speed="13.89" length="179.20" shape="189.60,404.80 10.40,404.80"/>
        <lane id="B2A2_1" index="1" speed="13.89" length="179.20" shape="189.60,401.60 10.40,401.60"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="13.89" length="179.20" shape="195.20,389.60 195.20,210.40"/>
        <lane id="B2B1_1" index="1" speed="13.89" length="179.20" shape="198.40,389.60 198.40,210.40"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" speed="13.89" length="179.20" shape="204.80,410.40 204.80,589.60"/>
        <lane id="B2B3_1" index="1" speed="13.89" length="179.20" shape="201.60,410.40 201.60,589.60"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" speed="13.89" length="179.20" shape="210.40,395.20 389.60,395.20"/>
        <lane id="B2C2_1" index="1" speed="13.89" length="179.20" shape="210.40,398.40 389.60,398.40"/>
    </edge>
    <edge id="B3A3" from="B3" to="A3" priority="-1">
        <lane id="B3A3_0" index="0" speed="13.89" length="179.20" shape="189.60,604.80 10.40,604.80"/>
        <lane id="B3A3_1" index="1" speed="13.89" length="179.20" shape="189.60,601.60 10.40,601.60"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" speed="13.89" length="179.20" shape="195.20,589.60 195.20,410.40"/>
        <lane id="B3B2_1" index="1" speed="13.89" length="179.20" shape="198.40,589.60 198.40,410.40"/>
    </edge>
    <edge id="B3B4" from="B3" to="B4" priority="-1">
        <lane id="B3B4_0" index="0" speed="13.89" length="179.20" shape="204.80,610.40 204.80,789.60"/>
        <lane id="B3B4_1" index="1" speed="13.89" length="179.20" shape="201.60,610.40 201.60,789.60"/>
    </edge>
    <edge id="B3C3" from="B3" to="C3" priority="-1">
        <lane id="B3C3_0" index="0" speed="13.89" length="179.20" shape="210.40,595.20 389.60,595.20"/>
        <lane id="B3C3_1" index="1" speed="13.89" length="179.20" shape="210.40,598.40 389.60,598.40"/>
    </edge>
    <edge id="B4A4" from="B4" to="A4" priority="-1">
        <lane id="B4A4_0" index="0" speed="13.89" length="183.20" shape="189.60,804.80 6.40,804.80"/>
        <lane id="B4A4_1" index="1" speed="13.89" length="183.20" shape="189.60,801.60 6.40,801.60"/>
    </edge>
    <edge id="B4B3" from="B4" to="B3" priority="-1">
        <lane id="B4B3_0" index="0" speed="13.89" length="179.20" shape="195.20,789.60 195.20,610.40"/>
        <lane id="B4B3_1" index="1" speed="13.89" length="179.20" shape="198.40,789.60 198.40,610.40"/>
    </edge>
    <edge id="B4C4" from="B4" to="C4" priority="-1">
        <lane id="B4C4_0" index="0" speed="13.89" length="179.20" shape="210.40,795.20 389.60,795.20"/>
        <lane id="B4C4_1" index="1" speed="13.89" length="179.20" shape="210.40,798.40 389.60,798.40"/>
    </edge>
    <edge id="C0B0" from="C0" to="B0" priority="-1">
        <lane id="C0B0_0" index="0" speed="13.89" length="179.20" shape="389.60,4.80 210.40,4.80"/>
        <lane id="C0B0_1" index="1" speed="13.89" length="179.20" shape="389.60,1.60 210.40,1.60"/>
    </edge>
    <edge id="C0C1" from="C0" to="C1" priority="-1">
        <lane id="C0C1_0" index="0" speed="13.89" length="179.20" shape="404.80,10.40 404.80,189.60"/>
        <lane id="C0C1_1" index="1" speed="13.89" length="179.20" shape="401.60,10.40 401.60,189.60"/>
    </edge>
    <edge id="C0D0" from="C0" to="D0" priority="-1">
        <lane id="C0D0_0" index="0" speed="13.89" length="179.20" shape="410.40,-4.80 589.60,-4.80"/>
        <lane id="C0D0_1" index="1" speed="13.89" length="179.20" shape="410.40,-1.60 589.60,-1.60"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" speed="13.89" length="179.20" shape="389.60,204.80 210.40,204.80"/>
        <lane id="C1B1_1" index="1" speed="13.89" length="179.20" shape="389.60,201.60 210.40,201.60"/>
    </edge>
    <edge id="C1C0" from="C1" to="C0" priority="-1">
        <lane id="C1C0_0" index="0" speed="13.89" length="179.20" shape="395.20,189.60 395.20,10.40"/>
        <lane id="C1C0_1" index="1" speed="13.89" length="179.20" shape="398.40,189.60 398.40,10.40"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" speed="13.89" length="179.20" shape="404.80,210.40 404.80,389.60"/>
        <lane id="C1C2_1" index="1" speed="13.89" length="179.20" shape="401.60,210.40 401.60,389.60"/>
    </edge>
    <edge id="C1D1" from="C1" to="D1" priority="-1">
        <lane id="C1D1_0" index="0" speed="13.89" length="179.20" shape="410.40,195.20 589.60,195.20"/>
        <lane id="C1D1_1" index="1" speed="13.89" length="179.20" shape="410.40,198.40 589.60,198.40"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1">
        <lane id="C2B2_0" index="0" speed="13.89" length="179.20" shape="389.60,404.80 210.40,404.80"/>
        <lane id="C2B2_1" index="1" speed="13.89" length="179.20" shape="389.60,401.60 210.40,401.60"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" speed="13.89" length="179.20" shape="395.20,389.60 395.20,210.40"/>
        <lane id="C2C1_1" index="1" speed="13.89" length="179.20" shape="398.40,389.60 398.40,210.40"/>
    </edge>
    <edge id="C2C3" from="C2" to="C3" priority="-1">
        <lane id="C2C3_0" index="0" speed="13.89" length="179.20" shape="404.80,410.40 404.80,589.60"/>
        <lane id="C2C3_1" index="1" speed="13.89" length="179.20" shape="401.60,410.40 401.60,589.60"/>
    </edge>
    <edge id="C2D2" from="C2" to="D2" priority="-1">
        <lane id="C2D2_0" index="0" speed="13.89" length="179.20" shape="410.40,395.20 589.60,395.20"/>
        <lane id="C2D2_1" index="1" speed="13.89" length="179.20" shape="410.40,398.40 589.60,398.40"/>
    </edge>
    <edge id="C3B3" from="C3" to="B3" priority="-1">
        <lane id="C3B3_0" index="0" speed="13.89" length="179.20" shape="389.60,604.80 210.40,604.80"/>
        <lane id="C3B3_1" index="1" speed="13.89" length="179.20" shape="389.60,601.60 210.40,601.60"/>
    </edge>
    <edge id="C3C2" from="C3" to="C2" priority="-1">
        <lane id="C3C2_0" index="0" speed="13.89" length="179.20" shape="395.20,589.60 395.20,410.40"/>
        <lane id="C3C2_1" index="1" speed="13.89" length="179.20" shape="398.40,589.60 398.40,410.40"/>
    </edge>
    <edge id="C3C4" from="C3" to="C4" priority="-1">
        <lane id="C3C4_0" index="0" speed="13.89" length="179.20" shape="404.80,610.40 404.80,789.60"/>
        <lane id="C3C4_1" index="1" speed="13.89" length="179.20" shape="401.60,610.40 401.60,789.60"/>
    </edge>
    <edge id="C3D3" from="C3" to="D3" priority="-1">
        <lane id="C3D3_0" index="0" speed="13.89" length="179.20" shape="410.40,595.20 589.60,595.20"/>
        <lane id="C3D3_1" index="1" speed="13.89" length="179.20" shape="410.40,598.40 589.60,598.40"/>
    </edge>
    <edge id="C4B4" from="C4" to="B4" priority="-1">
        <lane id="C4B4_0" index="0" speed="13.89" length="179.20" shape="389.60,804.80 210.40,804.80"/>
        <lane id="C4B4_1" index="1" speed="13.89" length="179.20" shape="389.60,801.60 210.40,801.60"/>
    </edge>
    <edge id="C4C3" from="C4" to="C3" priority="-1">
        <lane id="C4C3_0" index="0" speed="13.89" length="179.20" shape="395.20,789.60 395.20,610.40"/>
        <lane id="C4C3_1" index="1" speed="13.89" length="179.20" shape="398.40,789.60 398.40,610.40"/>
    </edge>
    <edge id="C4D4" from="C4" to="D4" priority="-1">
        <lane id="C4D4_0" index="0" speed="13.89" length="179.20" shape="410.40,795.20 589.60,795.20"/>
        <lane id="C4D4_1" index="1" speed="13.89" length="179.20" shape="410.40,798.40 589.60,798.40"/>
    </edge>
    <edge id="D0C0" from="D0" to="C0" priority="-1">
        <lane id="D0C0_0" index="0" speed="13.89" length="179.20" shape="589.60,4.80 410.40,4.80"/>
        <lane id="D0C0_1" index="1" speed="13.89" length="179.20" shape="589.60,1.60 410.40,1.60"/>
    </edge>
    <edge id="D0D1" from="D0" to="D1" priority="-1">
        <lane id="D0D1_0" index="0" speed="13.89" length="179.20" shape="604.80,10.40 604.80,189.60"/>
        <lane id="D0D1_1" index="1" speed="13.89" length="179.20" shape="601.60,10.40 601.60,189.60"/>
    </edge>
    <edge id="D0E0" from="D0" to="E0" priority="-1">
        <lane id="D0E0_0" index="0" speed="13.89" length="183.20" shape="610.40,-4.80 793.60,-4.80"/>
        <lane id="D0E0_1" index="1" speed="13.89" length="183.20" shape="610.40,-1.60 793.60,-1.60"/>
    </edge>
    <edge id="D1C1" from="D1" to="C1" priority="-1">
        <lane id="D1C1_0" index="0" speed="13.89" length="179.20" shape="589.60,204.80 410.40,204.80"/>
        <lane id="D1C1_1" index="1" speed="13.89" length="179.20" shape="589.60,201.60 410.40,201.60"/>
    </edge>
    <edge id="D1D0" from="D1" to="D0" priority="-1">
        <lane id="D1D0_0" index="0" speed="13.89" length="179.20" shape="595.20,189.60 595.20,10.40"/>
        <lane id="D1D0_1" index="1" speed="13.89" length="179.20" shape="598.40,189.60 598.40,10.40"/>
    </edge>
    <edge id="D1D2" from="D1" to="D2" priority="-1">
        <lane id="D1D2_0" index="0" speed="13.89" length="179.20" shape="604.80,210.40 604.80,389.60"/>
        <lane id="D1D2_1" index="1" speed="13.89" length="179.20" shape="601.60,210.40 601.60,389.60"/>
    </edge>
    <edge id="D1E1" from="D1" to="E1" priority="-1">
        <lane id="D1E1_0" index="0" speed="13.89" length="179.20" shape="610.40,195.20 789.60,195.20"/>
        <lane id="D1E1_1" index="1" speed="13.89" length="179.20" shape="610.40,198.40 789.60,198.40"/>
    </edge>
    <edge id="D2C2" from="D2" to="C2" priority="-1">
        <lane id="D2C2_0" index="0" speed="13.89" length="179.20" shape="589.60,404.80 410.40,404.80"/>
        <lane id="D2C2_1" index="1" speed="13.89" length="179.20" shape="589.60,401.60 410.40,401.60"/>
    </edge>
    <edge id="D2D1" from="D2" to="D1" priority="-1">
        <lane id="D2D1_0" index="0" speed="13.89" length="179.20" shape="595.20,389.60 595.20,210.40"/>
        <lane id="D2D1_1" index="1" speed="13.89" length="179.20" shape="598.40,389.60 598.40,210.40"/>
    </edge>
    <edge id="D2D3" from="D2" to="D3" priority="-1">
        <lane id="D2D3_0" index="0" speed="13.89" length="179.20" shape="604.80,410.40 604.80,589.60"/>
        <lane id="D2D3_1" index="1" speed="13.89" length="179.20" shape="601.60,410.40 601.60,589.60"/>
    </edge>
    <edge id="D2E2" from="D2" to="E2" priority="-1">
        <lane id="D2E2_0" index="0" speed="13.89" length="179.20" shape="610.40,395.20 789.60,395.20"/>
        <lane id="D2E2_1" index="1" speed="13.89" length="179.20" shape="610.40,398.40 789.60,398.40"/>
    </edge>
    <edge id="D3C3" from="D3" to="C3" priority="-1">
        <lane id="D3C3_0" index="0" speed="13.89" length="179.20" shape="589.60,604.80 410.40,604.80"/>
        <lane id="D3C3_1" index="1" speed="13.89" length="179.20" shape="589.60,601.60 410.40,601.60"/>
    </edge>
    <edge id="D3D2" from="D3" to="D2" priority="-1">
        <lane id="D3D2_0" index="0" speed="13.89" length="179.20" shape="595.20,589.60 595.20,410.40"/>
        <lane id="D3D2_1" index="1" speed="13.89" length="179.20" shape="598.40,589.60 598.40,410.40"/>
    </edge>
    <edge id="D3D4" from="D3" to="D4" priority="-1">
        <lane id="D3D4_0" index="0" speed="13.89" length="179.20" shape="604.80,610.40 604.80,789.60"/>
        <lane id="D3D4_1" index="1" speed="13.89" length="179.20" shape="601.60,610.40 601.60,789.60"/>
    </edge>
    <edge id="D3E3" from="D3" to="E3" priority="-1">
        <lane id="D3E3_0" index="0" speed="13.89" length="179.20" shape="610.40,595.20 789.60,595.20"/>
        <lane id="D3E3_1" index="1" speed="13.89" length="179.20" shape="610.40,598.40 789.60,598.40"/>
    </edge>
    <edge id="D4C4" from="D4" to="C4" priority="-1">
        <lane id="D4C4_0" index="0" speed="13.89" length="179.20" shape="589.60,804.80 410.40,804.80"/>
        <lane id="D4C4_1" index="1" speed="13.89" length="179.20" shape="589.60,801.60 410.40,801.60"/>
    </edge>
    <edge id="D4D3" from="D4" to="D3" priority="-1">
        <lane id="D4D3_0" index="0" speed="13.89" length="179.20" shape="595.20,789.60 595.20,610.40"/>
        <lane id="D4D3_1" index="1" speed="13.89" length="179.20" shape="598.40,789.60 598.40,610.40"/>
    </edge>
    <edge id="D4E4" from="D4" to="E4" priority="-1">
        <lane id="D4E4_0" index="0" speed="13.89" length="183.20" shape="610.40,795.20 793.60,795.20"/>
        <lane id="D4E4_1" index="1" speed="13.89" length="183.20" shape="610.40,798.40 793.60,798.40"/>
    </edge>
    <edge id="E0D0" from="E0" to="D0" priority="-1">
        <lane id="E0D0_0" index="0" speed="13.89" length="183.20" shape="793.60,4.80 610.40,4.80"/>
        <lane id="E0D0_1" index="1" speed="13.89" length="183.20" shape="793.60,1.60 610.40,1.60"/>
    </edge>
    <edge id="E0E1" from="E0" to="E1" priority="-1">
        <lane id="E0E1_0" index="0" speed="13.89" length="183.20" shape="804.80,6.40 804.80,189.60"/>
        <lane id="E0E1_1" index="1" speed="13.89" length="183.20" shape="801.60,6.40 801.60,189.60"/>
    </edge>
    <edge id="E1D1" from="E1" to="D1" priority="-1">
        <lane id="E1D1_0" index="0" speed="13.89" length="179.20" shape="789.60,204.80 610.40,204.80"/>
        <lane id="E1D1_1" index="1" speed="13.89" length="179.20" shape="789.60,201.60 610.40,201.60"/>
    </edge>
    <edge id="E1E0" from="E1" to="E0" priority="-1">
        <lane id="E1E0_0" index="0" speed="13.89" length="183.20" shape="795.20,189.60 795.20,6.40"/>
        <lane id="E1E0_1" index="1" speed="13.89" length="183.20" shape="798.40,189.60 798.40,6.40"/>
    </edge>
    <edge id="E1E2" from="E1" to="E2" priority="-1">
        <lane id="E1E2_0" index="0" speed="13.89" length="179.20" shape="804.80,210.40 804.80,389.60"/>
        <lane id="E1E2_1" index="1" speed="13.89" length="179.20" shape="801.60,210.40 801.60,389.60"/>
    </edge>
    <edge id="E2D2" from="E2" to="D2" priority="-1">
        <lane id="E2D2_0" index="0" speed="13.89" length="179.20" shape="789.60,404.80 610.40,404.80"/>
        <lane id="E2D2_1" index="1" speed="13.89" length="179.20" shape="789.60,401.60 610.40,401.60"/>
    </edge>
    <edge id="E2E1" from="E2" to="E1" priority="-1">
        <lane id="E2E1_0" index="0" speed="13.89" length="179.20" shape="795.20,389.60 795.20,210.40"/>
        <lane id="E2E1_1" index="1" speed="13.89" length="179.20" shape="798.40,389.60 798.40,210.40"/>
    </edge>
    <edge id="E2E3" from="E2" to="E3" priority="-1">
        <lane id="E2E3_0" index="0" speed="13.89" length="179.20" shape="804.80,410.40 804.80,589.60"/>
        <lane id="E2E3_1" index="1" speed="13.89" length="179.20" shape="801.60,410.40 801.60,589.60"/>
    </edge>
    <edge id="E3D3" from="E3" to="D3" priority="-1">
        <lane id="E3D3_0" index="0" speed="13.89" length="179.20" shape="789.60,604.80 610.40,604.80"/>
        <lane id="E3D3_1" index="1" speed="13.89" length="179.20" shape="789.60,601.60 610.40,601.60"/>
    </edge>
    <edge id="E3E2" from="E3" to="E2" priority="-1">
        <lane id="E3E2_0" index="0" speed="13.89" length="179.20" shape="795.20,589.60 795.20,410.40"/>
        <lane id="E3E2_1" index="1" speed="13.89" length="179.20" shape="798.40,589.60 798.40,410.40"/>
    </edge>
    <edge id="E3E4" from="E3" to="E4" priority="-1">
        <lane id="E3E4_0" index="0" speed="13.89" length="183.20" shape="804.80,610.40 804.80,793.60"/>
        <lane id="E3E4_1" index="1" speed="13.89" length="183.20" shape="801.60,610.40 801.60,793.60"/>
    </edge>
    <edge id="E4D4" from="E4" to="D4" priority="-1">
        <lane id="E4D4_0" index="0" speed="13.89" length="183.20" shape="793.60,804.80 610.40,804.80"/>
        <lane id="E4D4_1" index="1" speed="13.89" length="183.20" shape="793.60,801.60 610.40,801.60"/>
    </edge>
    <edge id="E4E3" from="E4" to="E3" priority="-1">
        <lane id="E4E3_0" index="0" speed="13.89" length="183.20" shape="795.20,793.60 795.20,610.40"/>
        <lane id="E4E3_1" index="1" speed="13.89" length="183.20" shape="798.40,793.60 798.40,610.40"/>
    </edge>

    <tlLogic id="A0" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGG"/>
        <phase duration="3"  state="yyyy"/>
        <phase duration="42" state="GGGG"/>
        <phase duration="3"  state="yyyy"/>
    </tlLogic>
    <tlLogic id="A1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGG"/>
        <phase duration="3"  state="yyyrrryyy"/>
        <phase duration="42" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyyrr"/>
    </tlLogic>
    <tlLogic id="A2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGG"/>
        <phase duration="3"  state="yyyrrryyy"/>
        <phase duration="42" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyyrr"/>
    </tlLogic>
    <tlLogic id="A3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGG"/>
        <phase duration="3"  state="yyyrrryyy"/>
        <phase duration="42" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyyrr"/>
    </tlLogic>
    <tlLogic id="A4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGG"/>
        <phase duration="3"  state="yyyy"/>
        <phase duration="42" state="GGGG"/>
        <phase duration="3"  state="yyyy"/>
    </tlLogic>
    <tlLogic id="B0" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGGGGg"/>
        <phase duration="3"  state="rrryyyyyy"/>
        <phase duration="42" state="GGGGrrrrr"/>
        <phase duration="3"  state="yyyyrrrrr"/>
    </tlLogic>
    <tlLogic id="B1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="B2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="B3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="B4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGG"/>
        <phase duration="3"  state="yyyrrryyy"/>
        <phase duration="42" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyyrr"/>
    </tlLogic>
    <tlLogic id="C0" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGGGGg"/>
        <phase duration="3"  state="rrryyyyyy"/>
        <phase duration="42" state="GGGGrrrrr"/>
        <phase duration="3"  state="yyyyrrrrr"/>
    </tlLogic>
    <tlLogic id="C1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="C2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="C3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="C4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGG"/>
        <phase duration="3"  state="yyyrrryyy"/>
        <phase duration="42" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyyrr"/>
    </tlLogic>
    <tlLogic id="D0" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGGGGg"/>
        <phase duration="3"  state="rrryyyyyy"/>
        <phase duration="42" state="GGGGrrrrr"/>
        <phase duration="3"  state="yyyyrrrrr"/>
    </tlLogic>
    <tlLogic id="D1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="D2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="D3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="D4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGG"/>
        <phase duration="3"  state="yyyrrryyy"/>
        <phase duration="42" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyyrr"/>
    </tlLogic>
    <tlLogic id="E0" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGG"/>
        <phase duration="3"  state="yyyy"/>
        <phase duration="42" state="GGGG"/>
        <phase duration="3"  state="yyyy"/>
    </tlLogic>
    <tlLogic id="E1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGGGgrrr"/>
        <phase duration="3"  state="yyyyyyrrr"/>
        <phase duration="42" state="GrrrrrGGG"/>
        <phase duration="3"  state="yrrrrryyy"/>
    </tlLogic>
    <tlLogic id="E2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGGGgrrr"/>
        <phase duration="3"  state="yyyyyyrrr"/>
        <phase duration="42" state="GrrrrrGGG"/>
        <phase duration="3"  state="yrrrrryyy"/>
    </tlLogic>
    <tlLogic id="E3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGGGgrrr"/>
        <phase duration="3"  state="yyyyyyrrr"/>
        <phase duration="42" state="GrrrrrGGG"/>
        <phase duration="3"  state="yrrrrryyy"/>
    </tlLogic>
    <tlLogic id="E4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGG"/>
        <phase duration="3"  state="yyyy"/>
        <phase duration="42" state="GGGG"/>
        <phase duration="3"  state="yyyy"/>
    </tlLogic>

    <junction id="A0" type="traffic_light" x="0.00" y="0.00" incLanes="A1A0_0 A1A0_1 B0A0_0 B0A0_1" intLanes=":A0_0_0 :A0_0_1 :A0_2_0 :A0_2_1" shape="-6.40,6.40 6.40,6.40 6.40,-6.40 2.49,-6.04 -0.71,-4.98 -3.20,-3.20 -4.98,-0.71 -6.04,2.49">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="A1" type="traffic_light" x="0.00" y="200.00" incLanes="A2A1_0 A2A1_1 B1A1_0 B1A1_1 A0A1_0 A0A1_1" intLanes=":A1_0_0 :A1_0_1 :A1_9_0 :A1_3_0 :A1_3_1 :A1_5_0 :A1_6_0 :A1_7_0 :A1_7_1" shape="-6.40,210.40 6.40,210.40 6.84,208.18 7.40,207.40 8.18,206.84 9.18,206.51 10.40,206.40 10.40,193.60 8.18,193.16 7.40,192.60 6.84,191.82 6.51,190.82 6.40,189.60 -6.40,189.60">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="A2" type="traffic_light" x="0.00" y="400.00" incLanes="A3A2_0 A3A2_1 B2A2_0 B2A2_1 A1A2_0 A1A2_1" intLanes=":A2_0_0 :A2_0_1 :A2_9_0 :A2_3_0 :A2_3_1 :A2_5_0 :A2_6_0 :A2_7_0 :A2_7_1" shape="-6.40,410.40 6.40,410.40 6.84,408.18 7.40,407.40 8.18,406.84 9.18,406.51 10.40,406.40 10.40,393.60 8.18,393.16 7.40,392.60 6.84,391.82 6.51,390.82 6.40,389.60 -6.40,389.60">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="A3" type="traffic_light" x="0.00" y="600.00" incLanes="A4A3_0 A4A3_1 B3A3_0 B3A3_1 A2A3_0 A2A3_1" intLanes=":A3_0_0 :A3_0_1 :A3_9_0 :A3_3_0 :A3_3_1 :A3_5_0 :A3_6_0 :A3_7_0 :A3_7_1" shape="-6.40,610.40 6.40,610.40 6.84,608.18 7.40,607.40 8.18,606.84 9.18,606.51 10.40,606.40 10.40,593.60 8.18,593.16 7.40,592.60 6.84,591.82 6.51,590.82 6.40,589.60 -6.40,589.60">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="A4" type="traffic_light" x="0.00" y="800.00" incLanes="B4A4_0 B4A4_1 A3A4_0 A3A4_1" intLanes=":A4_0_0 :A4_0_1 :A4_2_0 :A4_2_1" shape="6.40,806.40 6.40,793.60 -6.40,793.60 -6.04,797.51 -4.98,800.71 -3.20,803.20 -0.71,804.98 2.49,806.04">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B0" type="traffic_light" x="200.00" y="0.00" incLanes="B1B0_0 B1B0_1 C0B0_0 C0B0_1 A0B0_0 A0B0_1" intLanes=":B0_0_0 :B0_0_1 :B0_2_0 :B0_3_0 :B0_4_0 :B0_4_1 :B0_6_0 :B0_6_1 :B0_9_0" shape="193.60,10.40 206.40,10.40 206.84,8.18 207.40,7.40 208.18,6.84 209.18,6.51 210.40,6.40 210.40,-6.40 189.60,-6.40 189.60,6.40 191.82,6.84 192.60,7.40 193.16,8.18 193.49,9.18">
        <request index="0" response="000110000" foes="000110000" cont="0"/>
        <request index="1" response="000110000" foes="000110000" cont="0"/>
        <request index="2" response="111110000" foes="111110000" cont="0"/>
        <request index="3" response="000000000" foes="000000000" cont="0"/>
        <request index="4" response="000000000" foes="100000111" cont="0"/>
        <request index="5" response="000000000" foes="100000111" cont="0"/>
        <request index="6" response="000000000" foes="000000100" cont="0"/>
        <request index="7" response="000000000" foes="000000100" cont="0"/>
        <request index="8" response="000110000" foes="000110100" cont="1"/>
    </junction>
    <junction id="B1" type="traffic_light" x="200.00" y="200.00" incLanes="B2B1_0 B2B1_1 C1B1_0 C1B1_1 B0B1_0 B0B1_1 A1B1_0 A1B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_16_0 :B1_4_0 :B1_5_0 :B1_5_1 :B1_17_0 :B1_8_0 :B1_9_0 :B1_9_1 :B1_18_0 :B1_12_0 :B1_13_0 :B1_13_1 :B1_19_0" shape="193.60,210.40 206.40,210.40 206.84,208.18 207.40,207.40 208.18,206.84 209.18,206.51 210.40,206.40 210.40,193.60 208.18,193.16 207.40,192.60 206.84,191.82 206.51,190.82 206.40,189.60 193.60,189.60 193.16,191.82 192.60,192.60 191.82,193.16 190.82,193.49 189.60,193.60 189.60,206.40 191.82,206.84 192.60,207.40 193.16,208.18 193.49,209.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="B2" type="traffic_light" x="200.00" y="400.00" incLanes="B3B2_0 B3B2_1 C2B2_0 C2B2_1 B1B2_0 B1B2_1 A2B2_0 A2B2_1" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_16_0 :B2_4_0 :B2_5_0 :B2_5_1 :B2_17_0 :B2_8_0 :B2_9_0 :B2_9_1 :B2_18_0 :B2_12_0 :B2_13_0 :B2_13_1 :B2_19_0" shape="193.60,410.40 206.40,410.40 206.84,408.18 207.40,407.40 208.18,406.84 209.18,406.51 210.40,406.40 210.40,393.60 208.18,393.16 207.40,392.60 206.84,391.82 206.51,390.82 206.40,389.60 193.60,389.60 193.16,391.82 192.60,392.60 191.82,393.16 190.82,393.49 189.60,393.60 189.60,406.40 191.82,406.84 192.60,407.40 193.16,408.18 193.49,409.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="B3" type="traffic_light" x="200.00" y="600.00" incLanes="B4B3_0 B4B3_1 C3B3_0 C3B3_1 B2B3_0 B2B3_1 A3B3_0 A3B3_1" intLanes=":B3_0_0 :B3_1_0 :B3_1_1 :B3_16_0 :B3_4_0 :B3_5_0 :B3_5_1 :B3_17_0 :B3_8_0 :B3_9_0 :B3_9_1 :B3_18_0 :B3_12_0 :B3_13_0 :B3_13_1 :B3_19_0" shape="193.60,610.40 206.40,610.40 206.84,608.18 207.40,607.40 208.18,606.84 209.18,606.51 210.40,606.40 210.40,593.60 208.18,593.16 207.40,592.60 206.84,591.82 206.51,590.82 206.40,589.60 193.60,589.60 193.16,591.82 192.60,592.60 191.82,593.16 190.82,593.49 189.60,593.60 189.60,606.40 191.82,606.84 192.60,607.40 193.16,608.18 193.49,609.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="B4" type="traffic_light" x="200.00" y="800.00" incLanes="C4B4_0 C4B4_1 B3B4_0 B3B4_1 A4B4_0 A4B4_1" intLanes=":B4_0_0 :B4_0_1 :B4_9_0 :B4_3_0 :B4_3_1 :B4_5_0 :B4_6_0 :B4_7_0 :B4_7_1" shape="210.40,806.40 210.40,793.60 208.18,793.16 207.40,792.60 206.84,791.82 206.51,790.82 206.40,789.60 193.60,789.60 193.16,791.82 192.60,792.60 191.82,793.16 190.82,793.49 189.60,793.60 189.60,806.40">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="C0" type="traffic_light" x="400.00" y="0.00" incLanes="C1C0_0 C1C0_1 D0C0_0 D0C0_1 B0C0_0 B0C0_1" intLanes=":C0_0_0 :C0_0_1 :C0_2_0 :C0_3_0 :C0_4_0 :C0_4_1 :C0_6_0 :C0_6_1 :C0_9_0" shape="393.60,10.40 406.40,10.40 406.84,8.18 407.40,7.40 408.18,6.84 409.18,6.51 410.40,6.40 410.40,-6.40 389.60,-6.40 389.60,6.40 391.82,6.84 392.60,7.40 393.16,8.18 393.49,9.18">
        <request index="0" response="000110000" foes="000110000" cont="0"/>
        <request index="1" response="000110000" foes="000110000" cont="0"/>
        <request index="2" response="111110000" foes="111110000" cont="0"/>
        <request index="3" response="000000000" foes="000000000" cont="0"/>
        <request index="4" response="000000000" foes="100000111" cont="0"/>
        <request index="5" response="000000000" foes="100000111" cont="0"/>
        <request index="6" response="000000000" foes="000000100" cont="0"/>
        <request index="7" response="000000000" foes="000000100" cont="0"/>
        <request index="8" response="000110000" foes="000110100" cont="1"/>
    </junction>
    <junction id="C1" type="traffic_light" x="400.00" y="200.00" incLanes="C2C1_0 C2C1_1 D1C1_0 D1C1_1 C0C1_0 C0C1_1 B1C1_0 B1C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_16_0 :C1_4_0 :C1_5_0 :C1_5_1 :C1_17_0 :C1_8_0 :C1_9_0 :C1_9_1 :C1_18_0 :C1_12_0 :C1_13_0 :C1_13_1 :C1_19_0" shape="393.60,210.40 406.40,210.40 406.84,208.18 407.40,207.40 408.18,206.84 409.18,206.51 410.40,206.40 410.40,193.60 408.18,193.16 407.40,192.60 406.84,191.82 406.51,190.82 406.40,189.60 393.60,189.60 393.16,191.82 392.60,192.60 391.82,193.16 390.82,193.49 389.60,193.60 389.60,206.40 391.82,206.84 392.60,207.40 393.16,208.18 393.49,209.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="C2" type="traffic_light" x="400.00" y="400.00" incLanes="C3C2_0 C3C2_1 D2C2_0 D2C2_1 C1C2_0 C1C2_1 B2C2_0 B2C2_1" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_16_0 :C2_4_0 :C2_5_0 :C2_5_1 :C2_17_0 :C2_8_0 :C2_9_0 :C2_9_1 :C2_18_0 :C2_12_0 :C2_13_0 :C2_13_1 :C2_19_0" shape="393.60,410.40 406.40,410.40 406.84,408.18 407.40,407.40 408.18,406.84 409.18,406.51 410.40,406.40 410.40,393.60 408.18,393.16 407.40,392.60 406.84,391.82 406.51,390.82 406.40,389.60 393.60,389.60 393.16,391.82 392.60,392.60 391.82,393.16 390.82,393.49 389.60,393.60 389.60,406.40 391.82,406.84 392.60,407.40 393.16,408.18 393.49,409.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="C3" type="traffic_light" x="400.00" y="600.00" incLanes="C4C3_0 C4C3_1 D3C3_0 D3C3_1 C2C3_0 C2C3_1 B3C3_0 B3C3_1" intLanes=":C3_0_0 :C3_1_0 :C3_1_1 :C3_16_0 :C3_4_0 :C3_5_0 :C3_5_1 :C3_17_0 :C3_8_0 :C3_9_0 :C3_9_1 :C3_18_0 :C3_12_0 :C3_13_0 :C3_13_1 :C3_19_0" shape="393.60,610.40 406.40,610.40 406.84,608.18 407.40,607.40 408.18,606.84 409.18,606.51 410.40,606.40 410.40,593.60 408.18,593.16 407.40,592.60 406.84,591.82 406.51,590.82 406.40,589.60 393.60,589.60 393.16,591.82 392.60,592.60 391.82,593.16 390.82,593.49 389.60,593.60 389.60,606.40 391.82,606.84 392.60,607.40 393.16,608.18 393.49,609.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="C4" type="traffic_light" x="400.00" y="800.00" incLanes="D4C4_0 D4C4_1 C3C4_0 C3C4_1 B4C4_0 B4C4_1" intLanes=":C4_0_0 :C4_0_1 :C4_9_0 :C4_3_0 :C4_3_1 :C4_5_0 :C4_6_0 :C4_7_0 :C4_7_1" shape="410.40,806.40 410.40,793.60 408.18,793.16 407.40,792.60 406.84,791.82 406.51,790.82 406.40,789.60 393.60,789.60 393.16,791.82 392.60,792.60 391.82,793.16 390.82,793.49 389.60,793.60 389.60,806.40">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="D0" type="traffic_light" x="600.00" y="0.00" incLanes="D1D0_0 D1D0_1 E0D0_0 E0D0_1 C0D0_0 C0D0_1" intLanes=":D0_0_0 :D0_0_1 :D0_2_0 :D0_3_0 :D0_4_0 :D0_4_1 :D0_6_0 :D0_6_1 :D0_9_0" shape="593.60,10.40 606.40,10.40 606.84,8.18 607.40,7.40 608.18,6.84 609.18,6.51 610.40,6.40 610.40,-6.40 589.60,-6.40 589.60,6.40 591.82,6.84 592.60,7.40 593.16,8.18 593.49,9.18">
        <request index="0" response="000110000" foes="000110000" cont="0"/>
        <request index="1" response="000110000" foes="000110000" cont="0"/>
        <request index="2" response="111110000" foes="111110000" cont="0"/>
        <request index="3" response="000000000" foes="000000000" cont="0"/>
        <request index="4" response="000000000" foes="100000111" cont="0"/>
        <request index="5" response="000000000" foes="100000111" cont="0"/>
        <request index="6" response="000000000" foes="000000100" cont="0"/>
        <request index="7" response="000000000" foes="000000100" cont="0"/>
        <request index="8" response="000110000" foes="000110100" cont="1"/>
    </junction>
    <junction id="D1" type="traffic_light" x="600.00" y="200.00" incLanes="D2D1_0 D2D1_1 E1D1_0 E1D1_1 D0D1_0 D0D1_1 C1D1_0 C1D1_1" intLanes=":D1_0_0 :D1_1_0 :D1_1_1 :D1_16_0 :D1_4_0 :D1_5_0 :D1_5_1 :D1_17_0 :D1_8_0 :D1_9_0 :D1_9_1 :D1_18_0 :D1_12_0 :D1_13_0 :D1_13_1 :D1_19_0" shape="593.60,210.40 606.40,210.40 606.84,208.18 607.40,207.40 608.18,206.84 609.18,206.51 610.40,206.40 610.40,193.60 608.18,193.16 607.40,192.60 606.84,191.82 606.51,190.82 606.40,189.60 593.60,189.60 593.16,191.82 592.60,192.60 591.82,193.16 590.82,193.49 589.60,193.60 589.60,206.40 591.82,206.84 592.60,207.40 593.16,208.18 593.49,209.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="D2" type="traffic_light" x="600.00" y="400.00" incLanes="D3D2_0 D3D2_1 E2D2_0 E2D2_1 D1D2_0 D1D2_1 C2D2_0 C2D2_1" intLanes=":D2_0_0 :D2_1_0 :D2_1_1 :D2_16_0 :D2_4_0 :D2_5_0 :D2_5_1 :D2_17_0 :D2_8_0 :D2_9_0 :D2_9_1 :D2_18_0 :D2_12_0 :D2_13_0 :D2_13_1 :D2_19_0" shape="593.60,410.40 606.40,410.40 606.84,408.18 607.40,407.40 608.18,406.84 609.18,406.51 610.40,406.40 610.40,393.60 608.18,393.16 607.40,392.60 606.84,391.82 606.51,390.82 606.40,389.60 593.60,389.60 593.16,391.82 592.60,392.60 591.82,393.16 590.82,393.49 589.60,393.60 589.60,406.40 591.82,406.84 592.60,407.40 593.16,408.18 593.49,409.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="D3" type="traffic_light" x="600.00" y="600.00" incLanes="D4D3_0 D4D3_1 E3D3_0 E3D3_1 D2D3_0 D2D3_1 C3D3_0 C3D3_1" intLanes=":D3_0_0 :D3_1_0 :D3_1_1 :D3_16_0 :D3_4_0 :D3_5_0 :D3_5_1 :D3_17_0 :D3_8_0 :D3_9_0 :D3_9_1 :D3_18_0 :D3_12_0 :D3_13_0 :D3_13_1 :D3_19_0" shape="593.60,610.40 606.40,610.40 606.84,608.18 607.40,607.40 608.18,606.84 609.18,606.51 610.40,606.40 610.40,593.60 608.18,593.16 607.40,592.60 606.84,591.82 606.51,590.82 606.40,589.60 593.60,589.60 593.16,591.82 592.60,592.60 591.82,593.16 590.82,593.49 589.60,593.60 589.60,606.40 591.82,606.84 592.60,607.40 593.16,608.18 593.49,609.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="D4" type="traffic_light" x="600.00" y="800.00" incLanes="E4D4_0 E4D4_1 D3D4_0 D3D4_1 C4D4_0 C4D4_1" intLanes=":D4_0_0 :D4_0_1 :D4_9_0 :D4_3_0 :D4_3_1 :D4_5_0 :D4_6_0 :D4_7_0 :D4_7_1" shape="610.40,806.40 610.40,793.60 608.18,793.16 607.40,792.60 606.84,791.82 606.51,790.82 606.40,789.60 593.60,789.60 593.16,791.82 592.60,792.60 591.82,793.16 590.82,793.49 589.60,793.60 589.60,806.40">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="E0" type="traffic_light" x="800.00" y="0.00" incLanes="E1E0_0 E1E0_1 D0E0_0 D0E0_1" intLanes=":E0_0_0 :E0_0_1 :E0_2_0 :E0_2_1" shape="793.60,6.40 806.40,6.40 806.04,2.49 804.98,-0.71 803.20,-3.20 800.71,-4.98 797.51,-6.04 793.60,-6.40">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="E1" type="traffic_light" x="800.00" y="200.00" incLanes="E2E1_0 E2E1_1 E0E1_0 E0E1_1 D1E1_0 D1E1_1" intLanes=":E1_0_0 :E1_1_0 :E1_1_1 :E1_3_0 :E1_3_1 :E1_9_0 :E1_6_0 :E1_6_1 :E1_8_0" shape="793.60,210.40 806.40,210.40 806.40,189.60 793.60,189.60 793.16,191.82 792.60,192.60 791.82,193.16 790.82,193.49 789.60,193.60 789.60,206.40 791.82,206.84 792.60,207.40 793.16,208.18 793.49,209.18">
        <request index="0" response="000000000" foes="000000000" cont="0"/>
        <request index="1" response="000000000" foes="111100000" cont="0"/>
        <request index="2" response="000000000" foes="111100000" cont="0"/>
        <request index="3" response="000000000" foes="100000000" cont="0"/>
        <request index="4" response="000000000" foes="100000000" cont="0"/>
        <request index="5" response="000000110" foes="100000110" cont="1"/>
        <request index="6" response="000000110" foes="000000110" cont="0"/>
        <request index="7" response="000000110" foes="000000110" cont="0"/>
        <request index="8" response="000111110" foes="000111110" cont="0"/>
    </junction>
    <junction id="E2" type="traffic_light" x="800.00" y="400.00" incLanes="E3E2_0 E3E2_1 E1E2_0 E1E2_1 D2E2_0 D2E2_1" intLanes=":E2_0_0 :E2_1_0 :E2_1_1 :E2_3_0 :E2_3_1 :E2_9_0 :E2_6_0 :E2_6_1 :E2_8_0" shape="793.60,410.40 806.40,410.40 806.40,389.60 793.60,389.60 793.16,391.82 792.60,392.60 791.82,393.16 790.82,393.49 789.60,393.60 789.60,406.40 791.82,406.84 792.60,407.40 793.16,408.18 793.49,409.18">
        <request index="0" response="000000000" foes="000000000" cont="0"/>
        <request index="1" response="000000000" foes="111100000" cont="0"/>
        <request index="2" response="000000000" foes="111100000" cont="0"/>
        <request index="3" response="000000000" foes="100000000" cont="0"/>
        <request index="4" response="000000000" foes="100000000" cont="0"/>
        <request index="5" response="000000110" foes="100000110" cont="1"/>
        <request index="6" response="000000110" foes="000000110" cont="0"/>
        <request index="7" response="000000110" foes="000000110" cont="0"/>
        <request index="8" response="000111110" foes="000111110" cont="0"/>
    </junction>
    <junction id="E3" type="traffic_light" x="800.00" y="600.00" incLanes="E4E3_0 E4E3_1 E2E3_0 E2E3_1 D3E3_0 D3E3_1" intLanes=":E3_0_0 :E3_1_0 :E3_1_1 :E3_3_0 :E3_3_1 :E3_9_0 :E3_6_0 :E3_6_1 :E3_8_0" shape="793.60,610.40 806.40,610.40 806.40,589.60 793.60,589.60 793.16,591.82 792.60,592.60 791.82,593.16 790.82,593.49 789.60,593.60 789.60,606.40 791.82,606.84 792.60,607.40 793.16,608.18 793.49,609.18">
        <request index="0" response="000000000" foes="000000000" cont="0"/>
        <request index="1" response="000000000" foes="111100000" cont="0"/>
        <request index="2" response="000000000" foes="111100000" cont="0"/>
        <request index="3" response="000000000" foes="100000000" cont="0"/>
        <request index="4" response="000000000" foes="100000000" cont="0"/>
        <request index="5" response="000000110" foes="100000110" cont="1"/>
        <request index="6" response="000000110" foes="000000110" cont="0"/>
        <request index="7" response="000000110" foes="000000110" cont="0"/>
        <request index="8" response="000111110" foes="000111110" cont="0"/>
    </junction>
    <junction id="E4" type="traffic_light" x="800.00" y="800.00" incLanes="E3E4_0 E3E4_1 D4E4_0 D4E4_1" intLanes=":E4_0_0 :E4_0_1 :E4_2_0 :E4_2_1" shape="806.40,793.60 793.60,793.60 793.60,806.40 797.51,806.04 800.71,804.98 803.20,803.20 804.98,800.71 806.04,797.51">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>

    <junction id=":A1_9_0" type="internal" x="-0.89" y="205.44" incLanes=":A1_2_0 A0A1_0 A0A1_1" intLanes=":A1_5_0 :A1_7_0 :A1_7_1"/>
    <junction id=":A2_9_0" type="internal" x="-0.89" y="405.44" incLanes=":A2_2_0 A1A2_0 A1A2_1" intLanes=":A2_5_0 :A2_7_0 :A2_7_1"/>
    <junction id=":A3_9_0" type="internal" x="-0.89" y="605.44" incLanes=":A3_2_0 A2A3_0 A2A3_1" intLanes=":A3_5_0 :A3_7_0 :A3_7_1"/>
    <junction id=":B0_9_0" type="internal" x="194.56" y="-0.89" incLanes=":B0_8_0 C0B0_0 C0B0_1" intLanes=":B0_2_0 :B0_4_0 :B0_4_1"/>
    <junction id=":B1_16_0" type="internal" x="199.11" y="205.44" incLanes=":B1_3_0 B0B1_0 B0B1_1" intLanes=":B1_5_0 :B1_5_1 :B1_7_0 :B1_8_0 :B1_9_0 :B1_9_1 :B1_13_0 :B1_13_1 :B1_15_0"/>
    <junction id=":B1_17_0" type="internal" x="205.44" y="200.89" incLanes=":B1_7_0 A1B1_0 A1B1_1" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_9_0 :B1_9_1 :B1_11_0 :B1_12_0 :B1_13_0 :B1_13_1"/>
    <junction id=":B1_18_0" type="internal" x="200.89" y="194.56" incLanes=":B1_11_0 B2B1_0 B2B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_5_0 :B1_5_1 :B1_7_0 :B1_13_0 :B1_13_1 :B1_15_0"/>
    <junction id=":B1_19_0" type="internal" x="194.56" y="199.11" incLanes=":B1_15_0 C1B1_0 C1B1_1" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_4_0 :B1_5_0 :B1_5_1 :B1_9_0 :B1_9_1 :B1_11_0"/>
    <junction id=":B2_16_0" type="internal" x="199.11" y="405.44" incLanes=":B2_3_0 B1B2_0 B1B2_1" intLanes=":B2_5_0 :B2_5_1 :B2_7_0 :B2_8_0 :B2_9_0 :B2_9_1 :B2_13_0 :B2_13_1 :B2_15_0"/>
    <junction id=":B2_17_0" type="internal" x="205.44" y="400.89" incLanes=":B2_7_0 A2B2_0 A2B2_1" intLanes=":B2_1_0 :B2_1_1 :B2_3_0 :B2_9_0 :B2_9_1 :B2_11_0 :B2_12_0 :B2_13_0 :B2_13_1"/>
    <junction id=":B2_18_0" type="internal" x="200.89" y="394.56" incLanes=":B2_11_0 B3B2_0 B3B2_1" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_5_0 :B2_5_1 :B2_7_0 :B2_13_0 :B2_13_1 :B2_15_0"/>
    <junction id=":B2_19_0" type="internal" x="194.56" y="399.11" incLanes=":B2_15_0 C2B2_0 C2B2_1" intLanes=":B2_1_0 :B2_1_1 :B2_3_0 :B2_4_0 :B2_5_0 :B2_5_1 :B2_9_0 :B2_9_1 :B2_11_0"/>
    <junction id=":B3_16_0" type="internal" x="199.11" y="605.44" incLanes=":B3_3_0 B2B3_0 B2B3_1" intLanes=":B3_5_0 :B3_5_1 :B3_7_0 :B3_8_0 :B3_9_0 :B3_9_1 :B3_13_0 :B3_13_1 :B3_15_0"/>
    <junction id=":B3_17_0" type="internal" x="205.44" y="600.89" incLanes=":B3_7_0 A3B3_0 A3B3_1" intLanes=":B3_1_0 :B3_1_1 :B3_3_0 :B3_9_0 :B3_9_1 :B3_11_0 :B3_12_0 :B3_13_0 :B3_13_1"/>
    <junction id=":B3_18_0" type="internal" x="200.89" y="594.56" incLanes=":B3_11_0 B4B3_0 B4B3_1" intLanes=":B3_0_0 :B3_1_0 :B3_1_1 :B3_5_0 :B3_5_1 :B3_7_0 :B3_13_0 :B3_13_1 :B3_15_0"/>
    <junction id=":B3_19_0" type="internal" x="194.56" y="599.11" incLanes=":B3_15_0 C3B3_0 C3B3_1" intLanes=":B3_1_0 :B3_1_1 :B3_3_0 :B3_4_0 :B3_5_0 :B3_5_1 :B3_9_0 :B3_9_1 :B3_11_0"/>
    <junction id=":B4_9_0" type="internal" x="205.44" y="800.89" incLanes=":B4_2_0 A4B4_0 A4B4_1" intLanes=":B4_5_0 :B4_7_0 :B4_7_1"/>
    <junction id=":C0_9_0" type="internal" x="394.56" y="-0.89" incLanes=":C0_8_0 D0C0_0 D0C0_1" intLanes=":C0_2_0 :C0_4_0 :C0_4_1"/>
    <junction id=":C1_16_0" type="internal" x="399.11" y="205.44" incLanes=":C1_3_0 C0C1_0 C0C1_1" intLanes=":C1_5_0 :C1_5_1 :C1_7_0 :C1_8_0 :C1_9_0 :C1_9_1 :C1_13_0 :C1_13_1 :C1_15_0"/>
    <junction id=":C1_17_0" type="internal" x="405.44" y="200.89" incLanes=":C1_7_0 B1C1_0 B1C1_1" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_9_0 :C1_9_1 :C1_11_0 :C1_12_0 :C1_13_0 :C1_13_1"/>
    <junction id=":C1_18_0" type="internal" x="400.89" y="194.56" incLanes=":C1_11_0 C2C1_0 C2C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_5_0 :C1_5_1 :C1_7_0 :C1_13_0 :C1_13_1 :C1_15_0"/>
    <junction id=":C1_19_0" type="internal" x="394.56" y="199.11" incLanes=":C1_15_0 D1C1_0 D1C1_1" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_4_0 :C1_5_0 :C1_5_1 :C1_9_0 :C1_9_1 :C1_11_0"/>
    <junction id=":C2_16_0" type="internal" x="399.11" y="405.44" incLanes=":C2_3_0 C1C2_0 C1C2_1" intLanes=":C2_5_0 :C2_5_1 :C2_7_0 :C2_8_0 :C2_9_0 :C2_9_1 :C2_13_0 :C2_13_1 :C2_15_0"/>
    <junction id=":C2_17_0" type="internal" x="405.44" y="400.89" incLanes=":C2_7_0 B2C2_0 B2C2_1" intLanes=":C2_1_0 :C2_1_1 :C2_3_0 :C2_9_0 :C2_9_1 :C2_11_0 :C2_12_0 :C2_13_0 :C2_13_1"/>
    <junction id=":C2_18_0" type="internal" x="400.89" y="394.56" incLanes=":C2_11_0 C3C2_0 C3C2_1" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_5_0 :C2_5_1 :C2_7_0 :C2_13_0 :C2_13_1 :C2_15_0"/>
    <junction id=":C2_19_0" type="internal" x="394.56" y="399.11" incLanes=":C2_15_0 D2C2_0 D2C2_1" intLanes=":C2_1_0 :C2_1_1 :C2_3_0 :C2_4_0 :C2_5_0 :C2_5_1 :C2_9_0 :C2_9_1 :C2_11_0"/>
    <junction id=":C3_16_0" type="internal" x="399.11" y="605.44" incLanes=":C3_3_0 C2C3_0 C2C3_1" intLanes=":C3_5_0 :C3_5_1 :C3_7_0 :C3_8_0 :C3_9_0 :C3_9_1 :C3_13_0 :C3_13_1 :C3_15_0"/>
    <junction id=":C3_17_0" type="internal" x="405.44" y="600.89" incLanes=":C3_7_0 B3C3_0 B3C3_1" intLanes=":C3_1_0 :C3_1_1 :C3_3_0 :C3_9_0 :C3_9_1 :C3_11_0 :C3_12_0 :C3_13_0 :C3_13_1"/>
    <junction id=":C3_18_0" type="internal" x="400.89" y="594.56" incLanes=":C3_11_0 C4C3_0 C4C3_1" intLanes=":C3_0_0 :C3_1_0 :C3_1_1 :C3_5_0 :C3_5_1 :C3_7_0 :C3_13_0 :C3_13_1 :C3_15_0"/>
    <junction id=":C3_19_0" type="internal" x="394.56" y="599.11" incLanes=":C3_15_0 D3C3_0 D3C3_1" intLanes=":C3_1_0 :C3_1_1 :C3_3_0 :C3_4_0 :C3_5_0 :C3_5_1 :C3_9_0 :C3_9_1 :C3_11_0"/>
    <junction id=":C4_9_0" type="internal" x="405.44" y="800.89" incLanes=":C4_2_0 B4C4_0 B4C4_1" intLanes=":C4_5_0 :C4_7_0 :C4_7_1"/>
    <junction id=":D0_9_0" type="internal" x="594.56" y="-0.89" incLanes=":D0_8_0 E0D0_0 E0D0_1" intLanes=":D0_2_0 :D0_4_0 :D0_4_1"/>
    <junction id=":D1_16_0" type="internal" x="599.11" y="205.44" incLanes=":D1_3_0 D0D1_0 D0D1_1" intLanes=":D1_5_0 :D1_5_1 :D1_7_0 :D1_8_0 :D1_9_0 :D1_9_1 :D1_13_0 :D1_13_1 :D1_15_0"/>
    <junction id=":D1_17_0" type="internal" x="605.44" y="200.89" incLanes=":D1_7_0 C1D1_0 C1D1_1" intLanes=":D1_1_0 :D1_1_1 :D1_3_0 :D1_9_0 :D1_9_1 :D1_11_0 :D1_12_0 :D1_13_0 :D1_13_1"/>
    <junction id=":D1_18_0" type="internal" x="600.89" y="194.56" incLanes=":D1_11_0 D2D1_0 D2D1_1" intLanes=":D1_0_0 :D1_1_0 :D1_1_1 :D1_5_0 :D1_5_1 :D1_7_0 :D1_13_0 :D1_13_1 :D1_15_0"/>
    <junction id=":D1_19_0" type="internal" x="594.56" y="199.11" incLanes=":D1_15_0 E1D1_0 E1D1_1" intLanes=":D1_1_0 :D1_1_1 :D1_3_0 :D1_4_0 :D1_5_0 :D1_5_1 :D1_9_0 :D1_9_1 :D1_11_0"/>
    <junction id=":D2_16_0" type="internal" x="599.11" y="405.44" incLanes=":D2_3_0 D1D2_0 D1D2_1" intLanes=":D2_5_0 :D2_5_1 :D2_7_0 :D2_8_0 :D2_9_0 :D2_9_1 :D2_13_0 :D2_13_1 :D2_15_0"/>
    <junction id=":D2_17_0" type="internal" x="605.44" y="400.89" incLanes=":D2_7_0 C2D2_0 C2D2_1" intLanes=":D2_1_0 :D2_1_1 :D2_3_0 :D2_9_0 :D2_9_1 :D2_11_0 :D2_12_0 :D2_13_0 :D2_13_1"/>
    <junction id=":D2_18_0" type="internal" x="600.89" y="394.56" incLanes=":D2_11_0 D3D2_0 D3D2_1" intLanes=":D2_0_0 :D2_1_0 :D2_1_1 :D2_5_0 :D2_5_1 :D2_7_0 :D2_13_0 :D2_13_1 :D2_15_0"/>
    <junction id=":D2_19_0" type="internal" x="594.56" y="399.11" incLanes=":D2_15_0 E2D2_0 E2D2_1" intLanes=":D2_1_0 :D2_1_1 :D2_3_0 :D2_4_0 :D2_5_0 :D2_5_1 :D2_9_0 :D2_9_1 :D2_11_0"/>
    <junction id=":D3_16_0" type="internal" x="599.11" y="605.44" incLanes=":D3_3_0 D2D3_0 D2D3_1" intLanes=":D3_5_0 :D3_5_1 :D3_7_0 :D3_8_0 :D3_9_0 :D3_9_1 :D3_13_0 :D3_13_1 :D3_15_0"/>
    <junction id=":D3_17_0" type="internal" x="605.44" y="600.89" incLanes=":D3_7_0 C3D3_0 C3D3_1" intLanes=":D3_1_0 :D3_1_1 :D3_3_0 :D3_9_0 :D3_9_1 :D3_11_0 :D3_12_0 :D3_13_0 :D3_13_1"/>
    <junction id=":D3_18_0" type="internal" x="600.89" y="594.56" incLanes=":D3_11_0 D4D3_0 D4D3_1" intLanes=":D3_0_0 :D3_1_0 :D3_1_1 :D3_5_0 :D3_5_1 :D3_7_0 :D3_13_0 :D3_13_1 :D3_15_0"/>
    <junction id=":D3_19_0" type="internal" x="594.56" y="599.11" incLanes=":D3_15_0 E3D3_0 E3D3_1" intLanes=":D3_1_0 :D3_1_1 :D3_3_0 :D3_4_0 :D3_5_0 :D3_5_1 :D3_9_0 :D3_9_1 :D3_11_0"/>
    <junction id=":D4_9_0" type="internal" x="605.44" y="800.89" incLanes=":D4_2_0 C4D4_0 C4D4_1" intLanes=":D4_5_0 :D4_7_0 :D4_7_1"/>
    <junction id=":E1_9_0" type="internal" x="800.89" y="194.56" incLanes=":E1_5_0 E2E1_0 E2E1_1" intLanes=":E1_1_0 :E1_1_1 :E1_8_0"/>
    <junction id=":E2_9_0" type="internal" x="800.89" y="394.56" incLanes=":E2_5_0 E3E2_0 E3E2_1" intLanes=":E2_1_0 :E2_1_1 :E2_8_0"/>
    <junction id=":E3_9_0" type="internal" x="800.89" y="594.56" incLanes=":E3_5_0 E4E3_0 E4E3_1" intLanes=":E3_1_0 :E3_1_1 :E3_8_0"/>

    <connection from="A0A1" to="A1B1" fromLane="0" toLane="0" via=":A1_6_0" tl="A1" linkIndex="6" dir="r" state="O"/>
    <connection from="A0A1" to="A1A2" fromLane="0" toLane="0" via=":A1_7_0" tl="A1" linkIndex="7" dir="s" state="O"/>
    <connection from="A0A1" to="A1A2" fromLane="1" toLane="1" via=":A1_7_1" tl="A1" linkIndex="8" dir="s" state="O"/>
    <connection from="A0B0" to="B0C0" fromLane="0" toLane="0" via=":B0_6_0" tl="B0" linkIndex="6" dir="s" state="O"/>
    <connection from="A0B0" to="B0C0" fromLane="1" toLane="1" via=":B0_6_1" tl="B0" linkIndex="7" dir="s" state="O"/>
    <connection from="A0B0" to="B0B1" fromLane="1" toLane="1" via=":B0_8_0" tl="B0" linkIndex="8" dir="l" state="o"/>
    <connection from="A1A0" to="A0B0" fromLane="0" toLane="0" via=":A0_0_0" tl="A0" linkIndex="0" dir="l" state="O"/>
    <connection from="A1A0" to="A0B0" fromLane="1" toLane="1" via=":A0_0_1" tl="A0" linkIndex="1" dir="l" state="O"/>
    <connection from="A1A2" to="A2B2" fromLane="0" toLane="0" via=":A2_6_0" tl="A2" linkIndex="6" dir="r" state="O"/>
    <connection from="A1A2" to="A2A3" fromLane="0" toLane="0" via=":A2_7_0" tl="A2" linkIndex="7" dir="s" state="O"/>
    <connection from="A1A2" to="A2A3" fromLane="1" toLane="1" via=":A2_7_1" tl="A2" linkIndex="8" dir="s" state="O"/>
    <connection from="A1B1" to="B1B0" fromLane="0" toLane="0" via=":B1_12_0" tl="B1" linkIndex="12" dir="r" state="o"/>
    <connection from="A1B1" to="B1C1" fromLane="0" toLane="0" via=":B1_13_0" tl="B1" linkIndex="13" dir="s" state="o"/>
    <connection from="A1B1" to="B1C1" fromLane="1" toLane="1" via=":B1_13_1" tl="B1" linkIndex="14" dir="s" state="o"/>
    <connection from="A1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_15_0" tl="B1" linkIndex="15" dir="l" state="o"/>
    <connection from="A2A1" to="A1A0" fromLane="0" toLane="0" via=":A1_0_0" tl="A1" linkIndex="0" dir="s" state="O"/>
    <connection from="A2A1" to="A1A0" fromLane="1" toLane="1" via=":A1_0_1" tl="A1" linkIndex="1" dir="s" state="O"/>
    <connection from="A2A1" to="A1B1" fromLane="1" toLane="1" via=":A1_2_0" tl="A1" linkIndex="2" dir="l" state="o"/>
    <connection from="A2A3" to="A3B3" fromLane="0" toLane="0" via=":A3_6_0" tl="A3" linkIndex="6" dir="r" state="O"/>
    <connection from="A2A3" to="A3A4" fromLane="0" toLane="0" via=":A3_7_0" tl="A3" linkIndex="7" dir="s" state="O"/>
    <connection from="A2A3" to="A3A4" fromLane="1" toLane="1" via=":A3_7_1" tl="A3" linkIndex="8" dir="s" state="O"/>
    <connection from="A2B2" to="B2B1" fromLane="0" toLane="0" via=":B2_12_0" tl="B2" linkIndex="12" dir="r" state="o"/>
    <connection from="A2B2" to="B2C2" fromLane="0" toLane="0" via=":B2_13_0" tl="B2" linkIndex="13" dir="s" state="o"/>
    <connection from="A2B2" to="B2C2" fromLane="1" toLane="1" via=":B2_13_1" tl="B2" linkIndex="14" dir="s" state="o"/>
    <connection from="A2B2" to="B2B3" fromLane="1" toLane="1" via=":B2_15_0" tl="B2" linkIndex="15" dir="l" state="o"/>
    <connection from="A3A2" to="A2A1" fromLane="0" toLane="0" via=":A2_0_0" tl="A2" linkIndex="0" dir="s" state="O"/>
    <connection from="A3A2" to="A2A1" fromLane="1" toLane="1" via=":A2_0_1" tl="A2" linkIndex="1" dir="s" state="O"/>
    <connection from="A3A2" to="A2B2" fromLane="1" toLane="1" via=":A2_2_0" tl="A2" linkIndex="2" dir="l" state="o"/>
    <connection from="A3A4" to="A4B4" fromLane="0" toLane="0" via=":A4_2_0" tl="A4" linkIndex="2" dir="r" state="O"/>
    <connection from="A3A4" to="A4B4" fromLane="1" toLane="1" via=":A4_2_1" tl="A4" linkIndex="3" dir="r" state="O"/>
    <connection from="A3B3" to="B3B2" fromLane="0" toLane="0" via=":B3_12_0" tl="B3" linkIndex="12" dir="r" state="o"/>
    <connection from="A3B3" to="B3C3" fromLane="0" toLane="0" via=":B3_13_0" tl="B3" linkIndex="13" dir="s" state="o"/>
    <connection from="A3B3" to="B3C3" fromLane="1" toLane="1" via=":B3_13_1" tl="B3" linkIndex="14" dir="s" state="o"/>
    <connection from="A3B3" to="B3B4" fromLane="1" toLane="1" via=":B3_15_0" tl="B3" linkIndex="15" dir="l" state="o"/>
    <connection from="A4A3" to="A3A2" fromLane="0" toLane="0" via=":A3_0_0" tl="A3" linkIndex="0" dir="s" state="O"/>
    <connection from="A4A3" to="A3A2" fromLane="1" toLane="1" via=":A3_0_1" tl="A3" linkIndex="1" dir="s" state="O"/>
    <connection from="A4A3" to="A3B3" fromLane="1" toLane="1" via=":A3_2_0" tl="A3" linkIndex="2" dir="l" state="o"/>
    <connection from="A4B4" to="B4B3" fromLane="0" toLane="0" via=":B4_6_0" tl="B4" linkIndex="6" dir="r" state="O"/>
    <connection from="A4B4" to="B4C4" fromLane="0" toLane="0" via=":B4_7_0" tl="B4" linkIndex="7" dir="s" state="O"/>
    <connection from="A4B4" to="B4C4" fromLane="1" toLane="1" via=":B4_7_1" tl="B4" linkIndex="8" dir="s" state="O"/>
    <connection from="B0A0" to="A0A1" fromLane="0" toLane="0" via=":A0_2_0" tl="A0" linkIndex="2" dir="r" state="O"/>
    <connection from="B0A0" to="A0A1" fromLane="1" toLane="1" via=":A0_2_1" tl="A0" linkIndex="3" dir="r" state="O"/>
    <connection from="B0B1" to="B1C1" fromLane="0" toLane="0" via=":B1_8_0" tl="B1" linkIndex="8" dir="r" state="O"/>
    <connection from="B0B1" to="B1B2" fromLane="0" toLane="0" via=":B1_9_0" tl="B1" linkIndex="9" dir="s" state="O"/>
    <connection from="B0B1" to="B1B2" fromLane="1" toLane="1" via=":B1_9_1" tl="B1" linkIndex="10" dir="s" state="O"/>
    <connection from="B0B1" to="B1A1" fromLane="1" toLane="1" via=":B1_11_0" tl="B1" linkIndex="11" dir="l" state="o"/>
    <connection from="B0C0" to="C0D0" fromLane="0" toLane="0" via=":C0_6_0" tl="C0" linkIndex="6" dir="s" state="O"/>
    <connection from="B0C0" to="C0D0" fromLane="1" toLane="1" via=":C0_6_1" tl="C0" linkIndex="7" dir="s" state="O"/>
    <connection from="B0C0" to="C0C1" fromLane="1" toLane="1" via=":C0_8_0" tl="C0" linkIndex="8" dir="l" state="o"/>
    <connection from="B1A1" to="A1A2" fromLane="0" toLane="0" via=":A1_3_0" tl="A1" linkIndex="3" dir="r" state="o"/>
    <connection from="B1A1" to="A1A2" fromLane="1" toLane="1" via=":A1_3_1" tl="A1" linkIndex="4" dir="r" state="o"/>
    <connection from="B1A1" to="A1A0" fromLane="1" toLane="1" via=":A1_5_0" tl="A1" linkIndex="5" dir="l" state="o"/>
    <connection from="B1B0" to="B0A0" fromLane="0" toLane="0" via=":B0_0_0" tl="B0" linkIndex="0" dir="r" state="o"/>
    <connection from="B1B0" to="B0A0" fromLane="1" toLane="1" via=":B0_0_1" tl="B0" linkIndex="1" dir="r" state="o"/>
    <connection from="B1B0" to="B0C0" fromLane="1" toLane="1" via=":B0_2_0" tl="B0" linkIndex="2" dir="l" state="o"/>
    <connection from="B1B2" to="B2C2" fromLane="0" toLane="0" via=":B2_8_0" tl="B2" linkIndex="8" dir="r" state="O"/>
    <connection from="B1B2" to="B2B3" fromLane="0" toLane="0" via=":B2_9_0" tl="B2" linkIndex="9" dir="s" state="O"/>
    <connection from="B1B2" to="B2B3" fromLane="1" toLane="1" via=":B2_9_1" tl="B2" linkIndex="10" dir="s" state="O"/>
    <connection from="B1B2" to="B2A2" fromLane="1" toLane="1" via=":B2_11_0" tl="B2" linkIndex="11" dir="l" state="o"/>
    <connection from="B1C1" to="C1C0" fromLane="0" toLane="0" via=":C1_12_0" tl="C1" linkIndex="12" dir="r" state="o"/>
    <connection from="B1C1" to="C1D1" fromLane="0" toLane="0" via=":C1_13_0" tl="C1" linkIndex="13" dir="s" state="o"/>
    <connection from="B1C1" to="C1D1" fromLane="1" toLane="1" via=":C1_13_1" tl="C1" linkIndex="14" dir="s" state="o"/>
    <connection from="B1C1" to="C1C2" fromLane="1" toLane="1" via=":C1_15_0" tl="C1" linkIndex="15" dir="l" state="o"/>
    <connection from="B2A2" to="A2A3" fromLane="0" toLane="0" via=":A2_3_0" tl="A2" linkIndex="3" dir="r" state="o"/>
    <connection from="B2A2" to="A2A3" fromLane="1" toLane="1" via=":A2_3_1" tl="A2" linkIndex="4" dir="r" state="o"/>
    <connection from="B2A2" to="A2A1" fromLane="1" toLane="1" via=":A2_5_0" tl="A2" linkIndex="5" dir="l" state="o"/>
    <connection from="B2B1" to="B1A1" fromLane="0" toLane="0" via=":B1_0_0" tl="B1" linkIndex="0" dir="r" state="O"/>
    <connection from="B2B1" to="B1B0" fromLane="0" toLane="0" via=":B1_1_0" tl="B1" linkIndex="1" dir="s" state="O"/>
    <connection from="B2B1" to="B1B0" fromLane="1" toLane="1" via=":B1_1_1" tl="B1" linkIndex="2" dir="s" state="O"/>
    <connection from="B2B1" to="B1C1" fromLane="1" toLane="1" via=":B1_3_0" tl="B1" linkIndex="3" dir="l" state="o"/>
    <connection from="B2B3" to="B3C3" fromLane="0" toLane="0" via=":B3_8_0" tl="B3" linkIndex="8" dir="r" state="O"/>
    <connection from="B2B3" to="B3B4" fromLane="0" toLane="0" via=":B3_9_0" tl="B3" linkIndex="9" dir="s" state="O"/>
    <connection from="B2B3" to="B3B4" fromLane="1" toLane="1" via=":B3_9_1" tl="B3" linkIndex="10" dir="s" state="O"/>
    <connection from="B2B3" to="B3A3" fromLane="1" toLane="1" via=":B3_11_0" tl="B3" linkIndex="11" dir="l" state="o"/>
    <connection from="B2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_12_0" tl="C2" linkIndex="12" dir="r" state="o"/>
    <connection from="B2C2" to="C2D2" fromLane="0" toLane="0" via=":C2_13_0" tl="C2" linkIndex="13" dir="s" state="o"/>
    <connection from="B2C2" to="C2D2" fromLane="1" toLane="1" via=":C2_13_1" tl="C2" linkIndex="14" dir="s" state="o"/>
    <connection from="B2C2" to="C2C3" fromLane="1" toLane="1" via=":C2_15_0" tl="C2" linkIndex="15" dir="l" state="o"/>
    <connection from="B3A3" to="A3A4" fromLane="0" toLane="0" via=":A3_3_0" tl="A3" linkIndex="3" dir="r" state="o"/>
    <connection from="B3A3" to="A3A4" fromLane="1" toLane="1" via=":A3_3_1" tl="A3" linkIndex="4" dir="r" state="o"/>
    <connection from="B3A3" to="A3A2" fromLane="1" toLane="1" via=":A3_5_0" tl="A3" linkIndex="5" dir="l" state="o"/>
    <connection from="B3B2" to="B2A2" fromLane="0" toLane="0" via=":B2_0_0" tl="B2" linkIndex="0" dir="r" state="O"/>
    <connection from="B3B2" to="B2B1" fromLane="0" toLane="0" via=":B2_1_0" tl="B2" linkIndex="1" dir="s" state="O"/>
    <connection from="B3B2" to="B2B1" fromLane="1" toLane="1" via=":B2_1_1" tl="B2" linkIndex="2" dir="s" state="O"/>
    <connection from="B3B2" to="B2C2" fromLane="1" toLane="1" via=":B2_3_0" tl="B2" linkIndex="3" dir="l" state="o"/>
    <connection from="B3B4" to="B4C4" fromLane="0" toLane="0" via=":B4_3_0" tl="B4" linkIndex="3" dir="r" state="o"/>
    <connection from="B3B4" to="B4C4" fromLane="1" toLane="1" via=":B4_3_1" tl="B4" linkIndex="4" dir="r" state="o"/>
    <connection from="B3B4" to="B4A4" fromLane="1" toLane="1" via=":B4_5_0" tl="B4" linkIndex="5" dir="l" state="o"/>
    <connection from="B3C3" to="C3C2" fromLane="0" toLane="0" via=":C3_12_0" tl="C3" linkIndex="12" dir="r" state="o"/>
    <connection from="B3C3" to="C3D3" fromLane="0" toLane="0" via=":C3_13_0" tl="C3" linkIndex="13" dir="s" state="o"/>
    <connection from="B3C3" to="C3D3" fromLane="1" toLane="1" via=":C3_13_1" tl="C3" linkIndex="14" dir="s" state="o"/>
    <connection from="B3C3" to="C3C4" fromLane="1" toLane="1" via=":C3_15_0" tl="C3" linkIndex="15" dir="l" state="o"/>
    <connection from="B4A4" to="A4A3" fromLane="0" toLane="0" via=":A4_0_0" tl="A4" linkIndex="0" dir="l" state="O"/>
    <connection from="B4A4" to="A4A3" fromLane="1" toLane="1" via=":A4_0_1" tl="A4" linkIndex="1" dir="l" state="O"/>
    <connection from="B4B3" to="B3A3" fromLane="0" toLane="0" via=":B3_0_0" tl="B3" linkIndex="0" dir="r" state="O"/>
    <connection from="B4B3" to="B3B2" fromLane="0" toLane="0" via=":B3_1_0" tl="B3" linkIndex="1" dir="s" state="O"/>
    <connection from="B4B3" to="B3B2" fromLane="1" toLane="1" via=":B3_1_1" tl="B3" linkIndex="2" dir="s" state="O"/>
    <connection from="B4B3" to="B3C3" fromLane="1" toLane="1" via=":B3_3_0" tl="B3" linkIndex="3" dir="l" state="o"/>
    <connection from="B4C4" to="C4C3" fromLane="0" toLane="0" via=":C4_6_0" tl="C4" linkIndex="6" dir="r" state="O"/>
    <connection from="B4C4" to="C4D4" fromLane="0" toLane="0" via=":C4_7_0" tl="C4" linkIndex="7" dir="s" state="O"/>
    <connection from="B4C4" to="C4D4" fromLane="1" toLane="1" via=":C4_7_1" tl="C4" linkIndex="8" dir="s" state="O"/>
    <connection from="C0B0" to="B0B1" fromLane="0" toLane="0" via=":B0_3_0" tl="B0" linkIndex="3" dir="r" state="O"/>
    <connection from="C0B0" to="B0A0" fromLane="0" toLane="0" via=":B0_4_0" tl="B0" linkIndex="4" dir="s" state="O"/>
    <connection from="C0B0" to="B0A0" fromLane="1" toLane="1" via=":B0_4_1" tl="B0" linkIndex="5" dir="s" state="O"/>
    <connection from="C0C1" to="C1D1" fromLane="0" toLane="0" via=":C1_8_0" tl="C1" linkIndex="8" dir="r" state="O"/>
    <connection from="C0C1" to="C1C2" fromLane="0" toLane="0" via=":C1_9_0" tl="C1" linkIndex="9" dir="s" state="O"/>
    <connection from="C0C1" to="C1C2" fromLane="1" toLane="1" via=":C1_9_1" tl="C1" linkIndex="10" dir="s" state="O"/>
    <connection from="C0C1" to="C1B1" fromLane="1" toLane="1" via=":C1_11_0" tl="C1" linkIndex="11" dir="l" state="o"/>
    <connection from="C0D0" to="D0E0" fromLane="0" toLane="0" via=":D0_6_0" tl="D0" linkIndex="6" dir="s" state="O"/>
    <connection from="C0D0" to="D0E0" fromLane="1" toLane="1" via=":D0_6_1" tl="D0" linkIndex="7" dir="s" state="O"/>
    <connection from="C0D0" to="D0D1" fromLane="1" toLane="1" via=":D0_8_0" tl="D0" linkIndex="8" dir="l" state="o"/>
    <connection from="C1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_4_0" tl="B1" linkIndex="4" dir="r" state="o"/>
    <connection from="C1B1" to="B1A1" fromLane="0" toLane="0" via=":B1_5_0" tl="B1" linkIndex="5" dir="s" state="o"/>
    <connection from="C1B1" to="B1A1" fromLane="1" toLane="1" via=":B1_5_1" tl="B1" linkIndex="6" dir="s" state="o"/>
    <connection from="C1B1" to="B1B0" fromLane="1" toLane="1" via=":B1_7_0" tl="B1" linkIndex="7" dir="l" state="o"/>
    <connection from="C1C0" to="C0B0" fromLane="0" toLane="0" via=":C0_0_0" tl="C0" linkIndex="0" dir="r" state="o"/>
    <connection from="C1C0" to="C0B0" fromLane="1" toLane="1" via=":C0_0_1" tl="C0" linkIndex="1" dir="r" state="o"/>
    <connection from="C1C0" to="C0D0" fromLane="1" toLane="1" via=":C0_2_0" tl="C0" linkIndex="2" dir="l" state="o"/>
    <connection from="C1C2" to="C2D2" fromLane="0" toLane="0" via=":C2_8_0" tl="C2" linkIndex="8" dir="r" state="O"/>
    <connection from="C1C2" to="C2C3" fromLane="0" toLane="0" via=":C2_9_0" tl="C2" linkIndex="9" dir="s" state="O"/>
    <connection from="C1C2" to="C2C3" fromLane="1" toLane="1" via=":C2_9_1" tl="C2" linkIndex="10" dir="s" state="O"/>
    <connection from="C1C2" to="C2B2" fromLane="1" toLane="1" via=":C2_11_0" tl="C2" linkIndex="11" dir="l" state="o"/>
    <connection from="C1D1" to="D1D0" fromLane="0" toLane="0" via=":D1_12_0" tl="D1" linkIndex="12" dir="r" state="o"/>
    <connection from="C1D1" to="D1E1" fromLane="0" toLane="0" via=":D1_13_0" tl="D1" linkIndex="13" dir="s" state="o"/>
    <connection from="C1D1" to="D1E1" fromLane="1" toLane="1" via=":D1_13_1" tl="D1" linkIndex="14" dir="s" state="o"/>
    <connection from="C1D1" to="D1D2" fromLane="1" toLane="1" via=":D1_15_0" tl="D1" linkIndex="15" dir="l" state="o"/>
    <connection from="C2B2" to="B2B3" fromLane="0" toLane="0" via=":B2_4_0" tl="B2" linkIndex="4" dir="r" state="o"/>
    <connection from="C2B2" to="B2A2" fromLane="0" toLane="0" via=":B2_5_0" tl="B2" linkIndex="5" dir="s" state="o"/>
    <connection from="C2B2" to="B2A2" fromLane="1" toLane="1" via=":B2_5_1" tl="B2" linkIndex="6" dir="s" state="o"/>
    <connection from="C2B2" to="B2B1" fromLane="1" toLane="1" via=":B2_7_0" tl="B2" linkIndex="7" dir="l" state="o"/>
    <connection from="C2C1" to="C1B1" fromLane="0" toLane="0" via=":C1_0_0" tl="C1" linkIndex="0" dir="r" state="O"/>
    <connection from="C2C1" to="C1C0" fromLane="0" toLane="0" via=":C1_1_0" tl="C1" linkIndex="1" dir="s" state="O"/>
    <connection from="C2C1" to="C1C0" fromLane="1" toLane="1" via=":C1_1_1" tl="C1" linkIndex="2" dir="s" state="O"/>
    <connection from="C2C1" to="C1D1" fromLane="1" toLane="1" via=":C1_3_0" tl="C1" linkIndex="3" dir="l" state="o"/>
    <connection from="C2C3" to="C3D3" fromLane="0" toLane="0" via=":C3_8_0" tl="C3" linkIndex="8" dir="r" state="O"/>
    <connection from="C2C3" to="C3C4" fromLane="0" toLane="0" via=":C3_9_0" tl="C3" linkIndex="9" dir="s" state="O"/>
    <connection from="C2C3" to="C3C4" fromLane="1" toLane="1" via=":C3_9_1" tl="C3" linkIndex="10" dir="s" state="O"/>
    <connection from="C2C3" to="C3B3" fromLane="1" toLane="1" via=":C3_11_0" tl="C3" linkIndex="11" dir="l" state="o"/>
    <connection from="C2D2" to="D2D1" fromLane="0" toLane="0" via=":D2_12_0" tl="D2" linkIndex="12" dir="r" state="o"/>
    <connection from="C2D2" to="D2E2" fromLane="0" toLane="0" via=":D2_13_0" tl="D2" linkIndex="13" dir="s" state="o"/>
    <connection from="C2D2" to="D2E2" fromLane="1" toLane="1" via=":D2_13_1" tl="D2" linkIndex="14" dir="s" state="o"/>
    <connection from="C2D2" to="D2D3" fromLane="1" toLane="1" via=":D2_15_0" tl="D2" linkIndex="15" dir="l" state="o"/>
    <connection from="C3B3" to="B3B4" fromLane="0" toLane="0" via=":B3_4_0" tl="B3" linkIndex="4" dir="r" state="o"/>
    <connection from="C3B3" to="B3A3" fromLane="0" toLane="0" via=":B3_5_0" tl="B3" linkIndex="5" dir="s" state="o"/>
    <connection from="C3B3" to="B3A3" fromLane="1" toLane="1" via=":B3_5_1" tl="B3" linkIndex="6" dir="s" state="o"/>
    <connection from="C3B3" to="B3B2" fromLane="1" toLane="1" via=":B3_7_0" tl="B3" linkIndex="7" dir="l" state="o"/>
    <connection from="C3C2" to="C2B2" fromLane="0" toLane="0" via=":C2_0_0" tl="C2" linkIndex="0" dir="r" state="O"/>
    <connection from="C3C2" to="C2C1" fromLane="0" toLane="0" via=":C2_1_0" tl="C2" linkIndex="1" dir="s" state="O"/>
    <connection from="C3C2" to="C2C1" fromLane="1" toLane="1" via=":C2_1_1" tl="C2" linkIndex="2" dir="s" state="O"/>
    <connection from="C3C2" to="C2D2" fromLane="1" toLane="1" via=":C2_3_0" tl="C2" linkIndex="3" dir="l" state="o"/>
    <connection from="C3C4" to="C4D4" fromLane="0" toLane="0" via=":C4_3_0" tl="C4" linkIndex="3" dir="r" state="o"/>
    <connection from="C3C4" to="C4D4" fromLane="1" toLane="1" via=":C4_3_1" tl="C4" linkIndex="4" dir="r" state="o"/>
    <connection from="C3C4" to="C4B4" fromLane="1" toLane="1" via=":C4_5_0" tl="C4" linkIndex="5" dir="l" state="o"/>
    <connection from="C3D3" to="D3D2" fromLane="0" toLane="0" via=":D3_12_0" tl="D3" linkIndex="12" dir="r" state="o"/>
    <connection from="C3D3" to="D3E3" fromLane="0" toLane="0" via=":D3_13_0" tl="D3" linkIndex="13" dir="s" state="o"/>
    <connection from="C3D3" to="D3E3" fromLane="1" toLane="1" via=":D3_13_1" tl="D3" linkIndex="14" dir="s" state="o"/>
    <connection from="C3D3" to="D3D4" fromLane="1" toLane="1" via=":D3_15_0" tl="D3" linkIndex="15" dir="l" state="o"/>
    <connection from="C4B4" to="B4A4" fromLane="0" toLane="0" via=":B4_0_0" tl="B4" linkIndex="0" dir="s" state="O"/>
    <connection from="C4B4" to="B4A4" fromLane="1" toLane="1" via=":B4_0_1" tl="B4" linkIndex="1" dir="s" state="O"/>
    <connection from="C4B4" to="B4B3" fromLane="1" toLane="1" via=":B4_2_0" tl="B4" linkIndex="2" dir="l" state="o"/>
    <connection from="C4C3" to="C3B3" fromLane="0" toLane="0" via=":C3_0_0" tl="C3" linkIndex="0" dir="r" state="O"/>
    <connection from="C4C3" to="C3C2" fromLane="0" toLane="0" via=":C3_1_0" tl="C3" linkIndex="1" dir="s" state="O"/>
    <connection from="C4C3" to="C3C2" fromLane="1" toLane="1" via=":C3_1_1" tl="C3" linkIndex="2" dir="s" state="O"/>
    <connection from="C4C3" to="C3D3" fromLane="1" toLane="1" via=":C3_3_0" tl="C3" linkIndex="3" dir="l" state="o"/>
    <connection from="C4D4" to="D4D3" fromLane="0" toLane="0" via=":D4_6_0" tl="D4" linkIndex="6" dir="r" state="O"/>
    <connection from="C4D4" to="D4E4" fromLane="0" toLane="0" via=":D4_7_0" tl="D4" linkIndex="7" dir="s" state="O"/>
    <connection from="C4D4" to="D4E4" fromLane="1" toLane="1" via=":D4_7_1" tl="D4" linkIndex="8" dir="s" state="O"/>
    <connection from="D0C0" to="C0C1" fromLane="0" toLane="0" via=":C0_3_0" tl="C0" linkIndex="3" dir="r" state="O"/>
    <connection from="D0C0" to="C0B0" fromLane="0" toLane="0" via=":C0_4_0" tl="C0" linkIndex="4" dir="s" state="O"/>
    <connection from="D0C0" to="C0B0" fromLane="1" toLane="1" via=":C0_4_1" tl="C0" linkIndex="5" dir="s" state="O"/>
    <connection from="D0D1" to="D1E1" fromLane="0" toLane="0" via=":D1_8_0" tl="D1" linkIndex="8" dir="r" state="O"/>
    <connection from="D0D1" to="D1D2" fromLane="0" toLane="0" via=":D1_9_0" tl="D1" linkIndex="9" dir="s" state="O"/>
    <connection from="D0D1" to="D1D2" fromLane="1" toLane="1" via=":D1_9_1" tl="D1" linkIndex="10" dir="s" state="O"/>
    <connection from="D0D1" to="D1C1" fromLane="1" toLane="1" via=":D1_11_0" tl="D1" linkIndex="11" dir="l" state="o"/>
    <connection from="D0E0" to="E0E1" fromLane="0" toLane="0" via=":E0_2_0" tl="E0" linkIndex="2" dir="l" state="O"/>
    <connection from="D0E0" to="E0E1" fromLane="1" toLane="1" via=":E0_2_1" tl="E0" linkIndex="3" dir="l" state="O"/>
    <connection from="D1C1" to="C1C2" fromLane="0" toLane="0" via=":C1_4_0" tl="C1" linkIndex="4" dir="r" state="o"/>
    <connection from="D1C1" to="C1B1" fromLane="0" toLane="0" via=":C1_5_0" tl="C1" linkIndex="5" dir="s" state="o"/>
    <connection from="D1C1" to="C1B1" fromLane="1" toLane="1" via=":C1_5_1" tl="C1" linkIndex="6" dir="s" state="o"/>
    <connection from="D1C1" to="C1C0" fromLane="1" toLane="1" via=":C1_7_0" tl="C1" linkIndex="7" dir="l" state="o"/>
    <connection from="D1D0" to="D0C0" fromLane="0" toLane="0" via=":D0_0_0" tl="D0" linkIndex="0" dir="r" state="o"/>
    <connection from="D1D0" to="D0C0" fromLane="1" toLane="1" via=":D0_0_1" tl="D0" linkIndex="1" dir="r" state="o"/>
    <connection from="D1D0" to="D0E0" fromLane="1" toLane="1" via=":D0_2_0" tl="D0" linkIndex="2" dir="l" state="o"/>
    <connection from="D1D2" to="D2E2" fromLane="0" toLane="0" via=":D2_8_0" tl="D2" linkIndex="8" dir="r" state="O"/>
    <connection from="D1D2" to="D2D3" fromLane="0" toLane="0" via=":D2_9_0" tl="D2" linkIndex="9" dir="s" state="O"/>
    <connection from="D1D2" to="D2D3" fromLane="1" toLane="1" via=":D2_9_1" tl="D2" linkIndex="10" dir="s" state="O"/>
    <connection from="D1D2" to="D2C2" fromLane="1" toLane="1" via=":D2_11_0" tl="D2" linkIndex="11" dir="l" state="o"/>
    <connection from="D1E1" to="E1E0" fromLane="0" toLane="0" via=":E1_6_0" tl="E1" linkIndex="6" dir="r" state="o"/>
    <connection from="D1E1" to="E1E0" fromLane="1" toLane="1" via=":E1_6_1" tl="E1" linkIndex="7" dir="r" state="o"/>
    <connection from="D1E1" to="E1E2" fromLane="1" toLane="1" via=":E1_8_0" tl="E1" linkIndex="8" dir="l" state="o"/>
    <connection from="D2C2" to="C2C3" fromLane="0" toLane="0" via=":C2_4_0" tl="C2" linkIndex="4" dir="r" state="o"/>
    <connection from="D2C2" to="C2B2" fromLane="0" toLane="0" via=":C2_5_0" tl="C2" linkIndex="5" dir="s" state="o"/>
    <connection from="D2C2" to="C2B2" fromLane="1" toLane="1" via=":C2_5_1" tl="C2" linkIndex="6" dir="s" state="o"/>
    <connection from="D2C2" to="C2C1" fromLane="1" toLane="1" via=":C2_7_0" tl="C2" linkIndex="7" dir="l" state="o"/>
    <connection from="D2D1" to="D1C1" fromLane="0" toLane="0" via=":D1_0_0" tl="D1" linkIndex="0" dir="r" state="O"/>
    <connection from="D2D1" to="D1D0" fromLane="0" toLane="0" via=":D1_1_0" tl="D1" linkIndex="1" dir="s" state="O"/>
    <connection from="D2D1" to="D1D0" fromLane="1" toLane="1" via=":D1_1_1" tl="D1" linkIndex="2" dir="s" state="O"/>
    <connection from="D2D1" to="D1E1" fromLane="1" toLane="1" via=":D1_3_0" tl="D1" linkIndex="3" dir="l" state="o"/>
    <connection from="D2D3" to="D3E3" fromLane="0" toLane="0" via=":D3_8_0" tl="D3" linkIndex="8" dir="r" state="O"/>
    <connection from="D2D3" to="D3D4" fromLane="0" toLane="0" via=":D3_9_0" tl="D3" linkIndex="9" dir="s" state="O"/>
    <connection from="D2D3" to="D3D4" fromLane="1" toLane="1" via=":D3_9_1" tl="D3" linkIndex="10" dir="s" state="O"/>
    <connection from="D2D3" to="D3C3" fromLane="1" toLane="1" via=":D3_11_0" tl="D3" linkIndex="11" dir="l" state="o"/>
    <connection from="D2E2" to="E2E1" fromLane="0" toLane="0" via=":E2_6_0" tl="E2" linkIndex="6" dir="r" state="o"/>
    <connection from="D2E2" to="E2E1" fromLane="1" toLane="1" via=":E2_6_1" tl="E2" linkIndex="7" dir="r" state="o"/>
    <connection from="D2E2" to="E2E3" fromLane="1" toLane="1" via=":E2_8_0" tl="E2" linkIndex="8" dir="l" state="o"/>
    <connection from="D3C3" to="C3C4" fromLane="0" toLane="0" via=":C3_4_0" tl="C3" linkIndex="4" dir="r" state="o"/>
    <connection from="D3C3" to="C3B3" fromLane="0" toLane="0" via=":C3_5_0" tl="C3" linkIndex="5" dir="s" state="o"/>
    <connection from="D3C3" to="C3B3" fromLane="1" toLane="1" via=":C3_5_1" tl="C3" linkIndex="6" dir="s" state="o"/>
    <connection from="D3C3" to="C3C2" fromLane="1" toLane="1" via=":C3_7_0" tl="C3" linkIndex="7" dir="l" state="o"/>
    <connection from="D3D2" to="D2C2" fromLane="0" toLane="0" via=":D2_0_0" tl="D2" linkIndex="0" dir="r" state="O"/>
    <connection from="D3D2" to="D2D1" fromLane="0" toLane="0" via=":D2_1_0" tl="D2" linkIndex="1" dir="s" state="O"/>
    <connection from="D3D2" to="D2D1" fromLane="1" toLane="1" via=":D2_1_1" tl="D2" linkIndex="2" dir="s" state="O"/>
    <connection from="D3D2" to="D2E2" fromLane="1" toLane="1" via=":D2_3_0" tl="D2" linkIndex="3" dir="l" state="o"/>
    <connection from="D3D4" to="D4E4" fromLane="0" toLane="0" via=":D4_3_0" tl="D4" linkIndex="3" dir="r" state="o"/>
    <connection from="D3D4" to="D4E4" fromLane="1" toLane="1" via=":D4_3_1" tl="D4" linkIndex="4" dir="r" state="o"/>
    <connection from="D3D4" to="D4C4" fromLane="1" toLane="1" via=":D4_5_0" tl="D4" linkIndex="5" dir="l" state="o"/>
    <connection from="D3E3" to="E3E2" fromLane="0" toLane="0" via=":E3_6_0" tl="E3" linkIndex="6" dir="r" state="o"/>
    <connection from="D3E3" to="E3E2" fromLane="1" toLane="1" via=":E3_6_1" tl="E3" linkIndex="7" dir="r" state="o"/>
    <connection from="D3E3" to="E3E4" fromLane="1" toLane="1" via=":E3_8_0" tl="E3" linkIndex="8" dir="l" state="o"/>
    <connection from="D4C4" to="C4B4" fromLane="0" toLane="0" via=":C4_0_0" tl="C4" linkIndex="0" dir="s" state="O"/>
    <connection from="D4C4" to="C4B4" fromLane="1" toLane="1" via=":C4_0_1" tl="C4" linkIndex="1" dir="s" state="O"/>
    <connection from="D4C4" to="C4C3" fromLane="1" toLane="1" via=":C4_2_0" tl="C4" linkIndex="2" dir="l" state="o"/>
    <connection from="D4D3" to="D3C3" fromLane="0" toLane="0" via=":D3_0_0" tl="D3" linkIndex="0" dir="r" state="O"/>
    <connection from="D4D3" to="D3D2" fromLane="0" toLane="0" via=":D3_1_0" tl="D3" linkIndex="1" dir="s" state="O"/>
    <connection from="D4D3" to="D3D2" fromLane="1" toLane="1" via=":D3_1_1" tl="D3" linkIndex="2" dir="s" state="O"/>
    <connection from="D4D3" to="D3E3" fromLane="1" toLane="1" via=":D3_3_0" tl="D3" linkIndex="3" dir="l" state="o"/>
    <connection from="D4E4" to="E4E3" fromLane="0" toLane="0" via=":E4_2_0" tl="E4" linkIndex="2" dir="r" state="O"/>
    <connection from="D4E4" to="E4E3" fromLane="1" toLane="1" via=":E4_2_1" tl="E4" linkIndex="3" dir="r" state="O"/>
    <connection from="E0D0" to="D0D1" fromLane="0" toLane="0" via=":D0_3_0" tl="D0" linkIndex="3" dir="r" state="O"/>
    <connection from="E0D0" to="D0C0" fromLane="0" toLane="0" via=":D0_4_0" tl="D0" linkIndex="4" dir="s" state="O"/>
    <connection from="E0D0" to="D0C0" fromLane="1" toLane="1" via=":D0_4_1" tl="D0" linkIndex="5" dir="s" state="O"/>
    <connection from="E0E1" to="E1E2" fromLane="0" toLane="0" via=":E1_3_0" tl="E1" linkIndex="3" dir="s" state="O"/>
    <connection from="E0E1" to="E1E2" fromLane="1" toLane="1" via=":E1_3_1" tl="E1" linkIndex="4" dir="s" state="O"/>
    <connection from="E0E1" to="E1D1" fromLane="1" toLane="1" via=":E1_5_0" tl="E1" linkIndex="5" dir="l" state="o"/>
    <connection from="E1D1" to="D1D2" fromLane="0" toLane="0" via=":D1_4_0" tl="D1" linkIndex="4" dir="r" state="o"/>
    <connection from="E1D1" to="D1C1" fromLane="0" toLane="0" via=":D1_5_0" tl="D1" linkIndex="5" dir="s" state="o"/>
    <connection from="E1D1" to="D1C1" fromLane="1" toLane="1" via=":D1_5_1" tl="D1" linkIndex="6" dir="s" state="o"/>
    <connection from="E1D1" to="D1D0" fromLane="1" toLane="1" via=":D1_7_0" tl="D1" linkIndex="7" dir="l" state="o"/>
    <connection from="E1E0" to="E0D0" fromLane="0" toLane="0" via=":E0_0_0" tl="E0" linkIndex="0" dir="r" state="O"/>
    <connection from="E1E0" to="E0D0" fromLane="1" toLane="1" via=":E0_0_1" tl="E0" linkIndex="1" dir="r" state="O"/>
    <connection from="E1E2" to="E2E3" fromLane="0" toLane="0" via=":E2_3_0" tl="E2" linkIndex="3" dir="s" state="O"/>
    <connection from="E1E2" to="E2E3" fromLane="1" toLane="1" via=":E2_3_1" tl="E2" linkIndex="4" dir="s" state="O"/>
    <connection from="E1E2" to="E2D2" fromLane="1" toLane="1" via=":E2_5_0" tl="E2" linkIndex="5" dir="l" state="o"/>
    <connection from="E2D2" to="D2D3" fromLane="0" toLane="0" via=":D2_4_0" tl="D2" linkIndex="4" dir="r" state="o"/>
    <connection from="E2D2" to="D2C2" fromLane="0" toLane="0" via=":D2_5_0" tl="D2" linkIndex="5" dir="s" state="o"/>
    <connection from="E2D2" to="D2C2" fromLane="1" toLane="1" via=":D2_5_1" tl="D2" linkIndex="6" dir="s" state="o"/>
    <connection from="E2D2" to="D2D1" fromLane="1" toLane="1" via=":D2_7_0" tl="D2" linkIndex="7" dir="l" state="o"/>
    <connection from="E2E1" to="E1D1" fromLane="0" toLane="0" via=":E1_0_0" tl="E1" linkIndex="0" dir="r" state="O"/>
    <connection from="E2E1" to="E1E0" fromLane="0" toLane="0" via=":E1_1_0" tl="E1" linkIndex="1" dir="s" state="O"/>
    <connection from="E2E1" to="E1E0" fromLane="1" toLane="1" via=":E1_1_1" tl="E1" linkIndex="2" dir="s" state="O"/>
    <connection from="E2E3" to="E3E4" fromLane="0" toLane="0" via=":E3_3_0" tl="E3" linkIndex="3" dir="s" state="O"/>
    <connection from="E2E3" to="E3E4" fromLane="1" toLane="1" via=":E3_3_1" tl="E3" linkIndex="4" dir="s" state="O"/>
    <connection from="E2E3" to="E3D3" fromLane="1" toLane="1" via=":E3_5_0" tl="E3" linkIndex="5" dir="l" state="o"/>
    <connection from="E3D3" to="D3D4" fromLane="0" toLane="0" via=":D3_4_0" tl="D3" linkIndex="4" dir="r" state="o"/>
    <connection from="E3D3" to="D3C3" fromLane="0" toLane="0" via=":D3_5_0" tl="D3" linkIndex="5" dir="s" state="o"/>
    <connection from="E3D3" to="D3C3" fromLane="1" toLane="1" via=":D3_5_1" tl="D3" linkIndex="6" dir="s" state="o"/>
    <connection from="E3D3" to="D3D2" fromLane="1" toLane="1" via=":D3_7_0" tl="D3" linkIndex="7" dir="l" state="o"/>
    <connection from="E3E2" to="E2D2" fromLane="0" toLane="0" via=":E2_0_0" tl="E2" linkIndex="0" dir="r" state="O"/>
    <connection from="E3E2" to="E2E1" fromLane="0" toLane="0" via=":E2_1_0" tl="E2" linkIndex="1" dir="s" state="O"/>
    <connection from="E3E2" to="E2E1" fromLane="1" toLane="1" via=":E2_1_1" tl="E2" linkIndex="2" dir="s" state="O"/>
    <connection from="E3E4" to="E4D4" fromLane="0" toLane="0" via=":E4_0_0" tl="E4" linkIndex="0" dir="l" state="O"/>
    <connection from="E3E4" to="E4D4" fromLane="1" toLane="1" via=":E4_0_1" tl="E4" linkIndex="1" dir="l" state="O"/>
    <connection from="E4D4" to="D4C4" fromLane="0" toLane="0" via=":D4_0_0" tl="D4" linkIndex="0" dir="s" state="O"/>
    <connection from="E4D4" to="D4C4" fromLane="1" toLane="1" via=":D4_0_1" tl="D4" linkIndex="1" dir="s" state="O"/>
    <connection from="E4D4" to="D4D3" fromLane="1" toLane="1" via=":D4_2_0" tl="D4" linkIndex="2" dir="l" state="o"/>
    <connection from="E4E3" to="E3D3" fromLane="0" toLane="0" via=":E3_0_0" tl="E3" linkIndex="0" dir="r" state="O"/>
    <connection from="E4E3" to="E3E2" fromLane="0" toLane="0" via=":E3_1_0" tl="E3" linkIndex="1" dir="s" state="O"/>
    <connection from="E4E3" to="E3E2" fromLane="1" toLane="1" via=":E3_1_1" tl="E3" linkIndex="2" dir="s" state="O"/>

    <connection from=":A0_0" to="A0B0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A0_0" to="A0B0" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":A0_2" to="A0A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_2" to="A0A1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A1_0" to="A1A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_0" to="A1A0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_2" to="A1B1" fromLane="0" toLane="1" via=":A1_9_0" dir="l" state="m"/>
    <connection from=":A1_9" to="A1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_3" to="A1A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_3" to="A1A2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A1_5" to="A1A0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_6" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_7" to="A1A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_7" to="A1A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_0" to="A2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_0" to="A2A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_2" to="A2B2" fromLane="0" toLane="1" via=":A2_9_0" dir="l" state="m"/>
    <connection from=":A2_9" to="A2B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_3" to="A2A3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_3" to="A2A3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A2_5" to="A2A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_6" to="A2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_7" to="A2A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_7" to="A2A3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A3_0" to="A3A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_0" to="A3A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A3_2" to="A3B3" fromLane="0" toLane="1" via=":A3_9_0" dir="l" state="m"/>
    <connection from=":A3_9" to="A3B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A3_3" to="A3A4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_3" to="A3A4" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A3_5" to="A3A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A3_6" to="A3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_7" to="A3A4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_7" to="A3A4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A4_0" to="A4A3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A4_0" to="A4A3" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":A4_2" to="A4B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A4_2" to="A4B4" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B0_0" to="B0A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_0" to="B0A0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B0_2" to="B0C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_3" to="B0B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_4" to="B0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_4" to="B0A0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_6" to="B0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_6" to="B0C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_8" to="B0B1" fromLane="0" toLane="1" via=":B0_9_0" dir="l" state="m"/>
    <connection from=":B0_9" to="B0B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_0" to="B1A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_3" to="B1C1" fromLane="0" toLane="1" via=":B1_16_0" dir="l" state="m"/>
    <connection from=":B1_16" to="B1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_4" to="B1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_5" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_5" to="B1A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_7" to="B1B0" fromLane="0" toLane="1" via=":B1_17_0" dir="l" state="m"/>
    <connection from=":B1_17" to="B1B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_8" to="B1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_9" to="B1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_9" to="B1B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_11" to="B1A1" fromLane="0" toLane="1" via=":B1_18_0" dir="l" state="m"/>
    <connection from=":B1_18" to="B1A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_12" to="B1B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_13" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_13" to="B1C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_15" to="B1B2" fromLane="0" toLane="1" via=":B1_19_0" dir="l" state="m"/>
    <connection from=":B1_19" to="B1B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_0" to="B2A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_3" to="B2C2" fromLane="0" toLane="1" via=":B2_16_0" dir="l" state="m"/>
    <connection from=":B2_16" to="B2C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_4" to="B2B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_5" to="B2A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_5" to="B2A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_7" to="B2B1" fromLane="0" toLane="1" via=":B2_17_0" dir="l" state="m"/>
    <connection from=":B2_17" to="B2B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_8" to="B2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_9" to="B2B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_9" to="B2B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_11" to="B2A2" fromLane="0" toLane="1" via=":B2_18_0" dir="l" state="m"/>
    <connection from=":B2_18" to="B2A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_12" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_13" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_13" to="B2C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_15" to="B2B3" fromLane="0" toLane="1" via=":B2_19_0" dir="l" state="m"/>
    <connection from=":B2_19" to="B2B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_0" to="B3A3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_1" to="B3B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_1" to="B3B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_3" to="B3C3" fromLane="0" toLane="1" via=":B3_16_0" dir="l" state="m"/>
    <connection from=":B3_16" to="B3C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_4" to="B3B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_5" to="B3A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_5" to="B3A3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_7" to="B3B2" fromLane="0" toLane="1" via=":B3_17_0" dir="l" state="m"/>
    <connection from=":B3_17" to="B3B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_8" to="B3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_9" to="B3B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_9" to="B3B4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_11" to="B3A3" fromLane="0" toLane="1" via=":B3_18_0" dir="l" state="m"/>
    <connection from=":B3_18" to="B3A3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_12" to="B3B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_13" to="B3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_13" to="B3C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_15" to="B3B4" fromLane="0" toLane="1" via=":B3_19_0" dir="l" state="m"/>
    <connection from=":B3_19" to="B3B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_0" to="B4A4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_0" to="B4A4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4_2" to="B4B3" fromLane="0" toLane="1" via=":B4_9_0" dir="l" state="m"/>
    <connection from=":B4_9" to="B4B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_3" to="B4C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_3" to="B4C4" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B4_5" to="B4A4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_6" to="B4B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_7" to="B4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_7" to="B4C4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":C0_2" to="C0D0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_3" to="C0C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_4" to="C0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_4" to="C0B0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_6" to="C0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_6" to="C0D0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_8" to="C0C1" fromLane="0" toLane="1" via=":C0_9_0" dir="l" state="m"/>
    <connection from=":C0_9" to="C0C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_0" to="C1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_3" to="C1D1" fromLane="0" toLane="1" via=":C1_16_0" dir="l" state="m"/>
    <connection from=":C1_16" to="C1D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_4" to="C1C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_5" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_5" to="C1B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_7" to="C1C0" fromLane="0" toLane="1" via=":C1_17_0" dir="l" state="m"/>
    <connection from=":C1_17" to="C1C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_8" to="C1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_9" to="C1C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_9" to="C1C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_11" to="C1B1" fromLane="0" toLane="1" via=":C1_18_0" dir="l" state="m"/>
    <connection from=":C1_18" to="C1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_12" to="C1C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_13" to="C1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_13" to="C1D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_15" to="C1C2" fromLane="0" toLane="1" via=":C1_19_0" dir="l" state="m"/>
    <connection from=":C1_19" to="C1C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_0" to="C2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_3" to="C2D2" fromLane="0" toLane="1" via=":C2_16_0" dir="l" state="m"/>
    <connection from=":C2_16" to="C2D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_4" to="C2C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_5" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_5" to="C2B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_7" to="C2C1" fromLane="0" toLane="1" via=":C2_17_0" dir="l" state="m"/>
    <connection from=":C2_17" to="C2C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_8" to="C2D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_9" to="C2C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_9" to="C2C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_11" to="C2B2" fromLane="0" toLane="1" via=":C2_18_0" dir="l" state="m"/>
    <connection from=":C2_18" to="C2B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_12" to="C2C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_13" to="C2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_13" to="C2D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_15" to="C2C3" fromLane="0" toLane="1" via=":C2_19_0" dir="l" state="m"/>
    <connection from=":C2_19" to="C2C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_0" to="C3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_1" to="C3C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_1" to="C3C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_3" to="C3D3" fromLane="0" toLane="1" via=":C3_16_0" dir="l" state="m"/>
    <connection from=":C3_16" to="C3D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_4" to="C3C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_5" to="C3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_5" to="C3B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_7" to="C3C2" fromLane="0" toLane="1" via=":C3_17_0" dir="l" state="m"/>
    <connection from=":C3_17" to="C3C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_8" to="C3D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_9" to="C3C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_9" to="C3C4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_11" to="C3B3" fromLane="0" toLane="1" via=":C3_18_0" dir="l" state="m"/>
    <connection from=":C3_18" to="C3B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_12" to="C3C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_13" to="C3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_13" to="C3D3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_15" to="C3C4" fromLane="0" toLane="1" via=":C3_19_0" dir="l" state="m"/>
    <connection from=":C3_19" to="C3C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_0" to="C4B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_0" to="C4B4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4_2" to="C4C3" fromLane="0" toLane="1" via=":C4_9_0" dir="l" state="m"/>
    <connection from=":C4_9" to="C4C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_3" to="C4D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_3" to="C4D4" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":C4_5" to="C4B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_6" to="C4C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_7" to="C4D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_7" to="C4D4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_0" to="D0C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_0" to="D0C0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":D0_2" to="D0E0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D0_3" to="D0D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_4" to="D0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_4" to="D0C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_6" to="D0E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_6" to="D0E0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_8" to="D0D1" fromLane="0" toLane="1" via=":D0_9_0" dir="l" state="m"/>
    <connection from=":D0_9" to="D0D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_0" to="D1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_1" to="D1D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_1" to="D1D0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_3" to="D1E1" fromLane="0" toLane="1" via=":D1_16_0" dir="l" state="m"/>
    <connection from=":D1_16" to="D1E1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_4" to="D1D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_5" to="D1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_5" to="D1C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_7" to="D1D0" fromLane="0" toLane="1" via=":D1_17_0" dir="l" state="m"/>
    <connection from=":D1_17" to="D1D0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_8" to="D1E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_9" to="D1D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_9" to="D1D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_11" to="D1C1" fromLane="0" toLane="1" via=":D1_18_0" dir="l" state="m"/>
    <connection from=":D1_18" to="D1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_12" to="D1D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_13" to="D1E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_13" to="D1E1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_15" to="D1D2" fromLane="0" toLane="1" via=":D1_19_0" dir="l" state="m"/>
    <connection from=":D1_19" to="D1D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_0" to="D2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_1" to="D2D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_1" to="D2D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_3" to="D2E2" fromLane="0" toLane="1" via=":D2_16_0" dir="l" state="m"/>
    <connection from=":D2_16" to="D2E2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_4" to="D2D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_5" to="D2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_5" to="D2C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_7" to="D2D1" fromLane="0" toLane="1" via=":D2_17_0" dir="l" state="m"/>
    <connection from=":D2_17" to="D2D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_8" to="D2E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_9" to="D2D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_9" to="D2D3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_11" to="D2C2" fromLane="0" toLane="1" via=":D2_18_0" dir="l" state="m"/>
    <connection from=":D2_18" to="D2C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_12" to="D2D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_13" to="D2E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_13" to="D2E2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_15" to="D2D3" fromLane="0" toLane="1" via=":D2_19_0" dir="l" state="m"/>
    <connection from=":D2_19" to="D2D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_0" to="D3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_1" to="D3D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_1" to="D3D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3_3" to="D3E3" fromLane="0" toLane="1" via=":D3_16_0" dir="l" state="m"/>
    <connection from=":D3_16" to="D3E3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_4" to="D3D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_5" to="D3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_5" to="D3C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3_7" to="D3D2" fromLane="0" toLane="1" via=":D3_17_0" dir="l" state="m"/>
    <connection from=":D3_17" to="D3D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_8" to="D3E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_9" to="D3D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_9" to="D3D4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3_11" to="D3C3" fromLane="0" toLane="1" via=":D3_18_0" dir="l" state="m"/>
    <connection from=":D3_18" to="D3C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_12" to="D3D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_13" to="D3E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_13" to="D3E3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3_15" to="D3D4" fromLane="0" toLane="1" via=":D3_19_0" dir="l" state="m"/>
    <connection from=":D3_19" to="D3D4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D4_0" to="D4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_0" to="D4C4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D4_2" to="D4D3" fromLane="0" toLane="1" via=":D4_9_0" dir="l" state="m"/>
    <connection from=":D4_9" to="D4D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D4_3" to="D4E4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_3" to="D4E4" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":D4_5" to="D4C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D4_6" to="D4D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_7" to="D4E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_7" to="D4E4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E0_0" to="E0D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E0_0" to="E0D0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":E0_2" to="E0E1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E0_2" to="E0E1" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":E1_0" to="E1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_1" to="E1E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_1" to="E1E0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1_3" to="E1E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_3" to="E1E2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1_5" to="E1D1" fromLane="0" toLane="1" via=":E1_9_0" dir="l" state="m"/>
    <connection from=":E1_9" to="E1D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E1_6" to="E1E0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_6" to="E1E0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":E1_8" to="E1E2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E2_0" to="E2D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_1" to="E2E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_1" to="E2E1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E2_3" to="E2E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_3" to="E2E3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E2_5" to="E2D2" fromLane="0" toLane="1" via=":E2_9_0" dir="l" state="m"/>
    <connection from=":E2_9" to="E2D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E2_6" to="E2E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_6" to="E2E1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":E2_8" to="E2E3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E3_0" to="E3D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_1" to="E3E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_1" to="E3E2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E3_3" to="E3E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_3" to="E3E4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E3_5" to="E3D3" fromLane="0" toLane="1" via=":E3_9_0" dir="l" state="m"/>
    <connection from=":E3_9" to="E3D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E3_6" to="E3E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_6" to="E3E2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":E3_8" to="E3E4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E4_0" to="E4D4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E4_0" to="E4D4" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":E4_2" to="E4E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_2" to="E4E3" fromLane="1" toLane="1" dir="r" state="M"/>

</net>
