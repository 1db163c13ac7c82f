<?xml version="1.0" encoding="UTF-8"?>
<collisions>
    <collision time="1811.60" type="collision" lane="e_1" pos="40.50" collider="v27" victim="v31" colliderType="aggressive" victimType="aggressive" colliderSpeed="33.72" victimSpeed="30.00"/>
</collisions>
