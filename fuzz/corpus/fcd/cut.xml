<fcd-export>
    <timestep time="0.00">
        <vehicle id="a" x="1.50" y="-2.25" speed="10.00" lane="e_0"/>
    </timestep>
    <timestep time="0.40">
        <vehicle id="a" x="1
