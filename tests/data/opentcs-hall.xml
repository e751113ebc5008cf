<?xml version="1.0" encoding="UTF-8" standalone="yes"?>
<model version="7.0.0" name="robotraffic-hall-fixture">
    <point name="r0c0" positionX="0" positionY="0" positionZ="0" vehicleOrientationAngle="NaN" type="PARK_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r0c1" positionX="5000" positionY="0" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r0c2" positionX="10000" positionY="0" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r0c3" positionX="15000" positionY="0" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r0c4" positionX="20000" positionY="0" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r0c5" positionX="25000" positionY="0" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r0c6" positionX="30000" positionY="0" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r0c7" positionX="35000" positionY="0" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r0c8" positionX="40000" positionY="0" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r0c9" positionX="45000" positionY="0" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r0c10" positionX="50000" positionY="0" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r0c11" positionX="55000" positionY="0" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r0c12" positionX="60000" positionY="0" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r0c13" positionX="65000" positionY="0" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r0c14" positionX="70000" positionY="0" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r0c15" positionX="75000" positionY="0" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r0c16" positionX="80000" positionY="0" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r0c17" positionX="85000" positionY="0" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r0c18" positionX="90000" positionY="0" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r0c19" positionX="95000" positionY="0" positionZ="0" vehicleOrientationAngle="NaN" type="PARK_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r1c0" positionX="0" positionY="5000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r1c1" positionX="5000" positionY="5000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r1c2" positionX="10000" positionY="5000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r1c3" positionX="15000" positionY="5000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r1c4" positionX="20000" positionY="5000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r1c5" positionX="25000" positionY="5000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r1c6" positionX="30000" positionY="5000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r1c7" positionX="35000" positionY="5000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r1c8" positionX="40000" positionY="5000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r1c9" positionX="45000" positionY="5000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r1c10" positionX="50000" positionY="5000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r1c11" positionX="55000" positionY="5000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r1c12" positionX="60000" positionY="5000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r1c13" positionX="65000" positionY="5000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r1c14" positionX="70000" positionY="5000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r1c15" positionX="75000" positionY="5000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r1c16" positionX="80000" positionY="5000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r1c17" positionX="85000" positionY="5000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r1c18" positionX="90000" positionY="5000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r1c19" positionX="95000" positionY="5000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r2c0" positionX="0" positionY="10000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r2c1" positionX="5000" positionY="10000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r2c2" positionX="10000" positionY="10000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r2c3" positionX="15000" positionY="10000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r2c4" positionX="20000" positionY="10000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r2c5" positionX="25000" positionY="10000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r2c6" positionX="30000" positionY="10000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r2c7" positionX="35000" positionY="10000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r2c8" positionX="40000" positionY="10000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r2c9" positionX="45000" positionY="10000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r2c10" positionX="50000" positionY="10000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r2c11" positionX="55000" positionY="10000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r2c12" positionX="60000" positionY="10000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r2c13" positionX="65000" positionY="10000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r2c14" positionX="70000" positionY="10000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r2c15" positionX="75000" positionY="10000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r2c16" positionX="80000" positionY="10000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r2c17" positionX="85000" positionY="10000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r2c18" positionX="90000" positionY="10000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r2c19" positionX="95000" positionY="10000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r3c0" positionX="0" positionY="15000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r3c1" positionX="5000" positionY="15000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r3c2" positionX="10000" positionY="15000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r3c3" positionX="15000" positionY="15000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r3c4" positionX="20000" positionY="15000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r3c5" positionX="25000" positionY="15000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r3c6" positionX="30000" positionY="15000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r3c7" positionX="35000" positionY="15000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r3c8" positionX="40000" positionY="15000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r3c9" positionX="45000" positionY="15000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r3c10" positionX="50000" positionY="15000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r3c11" positionX="55000" positionY="15000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r3c12" positionX="60000" positionY="15000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r3c13" positionX="65000" positionY="15000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r3c14" positionX="70000" positionY="15000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r3c15" positionX="75000" positionY="15000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r3c16" positionX="80000" positionY="15000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r3c17" positionX="85000" positionY="15000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r3c18" positionX="90000" positionY="15000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r3c19" positionX="95000" positionY="15000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r4c0" positionX="0" positionY="20000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r4c1" positionX="5000" positionY="20000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r4c2" positionX="10000" positionY="20000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r4c3" positionX="15000" positionY="20000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r4c4" positionX="20000" positionY="20000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r4c5" positionX="25000" positionY="20000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r4c6" positionX="30000" positionY="20000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r4c7" positionX="35000" positionY="20000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r4c8" positionX="40000" positionY="20000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r4c9" positionX="45000" positionY="20000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r4c10" positionX="50000" positionY="20000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r4c11" positionX="55000" positionY="20000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r4c12" positionX="60000" positionY="20000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r4c13" positionX="65000" positionY="20000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r4c14" positionX="70000" positionY="20000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r4c15" positionX="75000" positionY="20000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r4c16" positionX="80000" positionY="20000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r4c17" positionX="85000" positionY="20000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r4c18" positionX="90000" positionY="20000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r4c19" positionX="95000" positionY="20000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r5c0" positionX="0" positionY="25000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r5c1" positionX="5000" positionY="25000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r5c2" positionX="10000" positionY="25000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r5c3" positionX="15000" positionY="25000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r5c4" positionX="20000" positionY="25000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r5c5" positionX="25000" positionY="25000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r5c6" positionX="30000" positionY="25000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r5c7" positionX="35000" positionY="25000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r5c8" positionX="40000" positionY="25000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r5c9" positionX="45000" positionY="25000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r5c10" positionX="50000" positionY="25000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r5c11" positionX="55000" positionY="25000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r5c12" positionX="60000" positionY="25000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r5c13" positionX="65000" positionY="25000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r5c14" positionX="70000" positionY="25000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r5c15" positionX="75000" positionY="25000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r5c16" positionX="80000" positionY="25000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r5c17" positionX="85000" positionY="25000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r5c18" positionX="90000" positionY="25000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r5c19" positionX="95000" positionY="25000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r6c0" positionX="0" positionY="30000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r6c1" positionX="5000" positionY="30000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r6c2" positionX="10000" positionY="30000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r6c3" positionX="15000" positionY="30000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r6c4" positionX="20000" positionY="30000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r6c5" positionX="25000" positionY="30000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r6c6" positionX="30000" positionY="30000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r6c7" positionX="35000" positionY="30000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r6c8" positionX="40000" positionY="30000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r6c9" positionX="45000" positionY="30000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r6c10" positionX="50000" positionY="30000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r6c11" positionX="55000" positionY="30000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r6c12" positionX="60000" positionY="30000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r6c13" positionX="65000" positionY="30000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r6c14" positionX="70000" positionY="30000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r6c15" positionX="75000" positionY="30000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r6c16" positionX="80000" positionY="30000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r6c17" positionX="85000" positionY="30000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r6c18" positionX="90000" positionY="30000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r6c19" positionX="95000" positionY="30000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r7c0" positionX="0" positionY="35000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r7c1" positionX="5000" positionY="35000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r7c2" positionX="10000" positionY="35000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r7c3" positionX="15000" positionY="35000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r7c4" positionX="20000" positionY="35000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r7c5" positionX="25000" positionY="35000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r7c6" positionX="30000" positionY="35000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r7c7" positionX="35000" positionY="35000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r7c8" positionX="40000" positionY="35000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r7c9" positionX="45000" positionY="35000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r7c10" positionX="50000" positionY="35000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r7c11" positionX="55000" positionY="35000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r7c12" positionX="60000" positionY="35000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r7c13" positionX="65000" positionY="35000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r7c14" positionX="70000" positionY="35000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r7c15" positionX="75000" positionY="35000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r7c16" positionX="80000" positionY="35000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r7c17" positionX="85000" positionY="35000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r7c18" positionX="90000" positionY="35000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r7c19" positionX="95000" positionY="35000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r8c0" positionX="0" positionY="40000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r8c1" positionX="5000" positionY="40000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r8c2" positionX="10000" positionY="40000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r8c3" positionX="15000" positionY="40000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r8c4" positionX="20000" positionY="40000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r8c5" positionX="25000" positionY="40000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r8c6" positionX="30000" positionY="40000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r8c7" positionX="35000" positionY="40000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r8c8" positionX="40000" positionY="40000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r8c9" positionX="45000" positionY="40000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r8c10" positionX="50000" positionY="40000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r8c11" positionX="55000" positionY="40000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r8c12" positionX="60000" positionY="40000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r8c13" positionX="65000" positionY="40000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r8c14" positionX="70000" positionY="40000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r8c15" positionX="75000" positionY="40000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r8c16" positionX="80000" positionY="40000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r8c17" positionX="85000" positionY="40000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r8c18" positionX="90000" positionY="40000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r8c19" positionX="95000" positionY="40000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r9c0" positionX="0" positionY="45000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r9c1" positionX="5000" positionY="45000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r9c2" positionX="10000" positionY="45000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r9c3" positionX="15000" positionY="45000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r9c4" positionX="20000" positionY="45000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r9c5" positionX="25000" positionY="45000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r9c6" positionX="30000" positionY="45000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r9c7" positionX="35000" positionY="45000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r9c8" positionX="40000" positionY="45000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r9c9" positionX="45000" positionY="45000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r9c10" positionX="50000" positionY="45000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r9c11" positionX="55000" positionY="45000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r9c12" positionX="60000" positionY="45000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r9c13" positionX="65000" positionY="45000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r9c14" positionX="70000" positionY="45000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r9c15" positionX="75000" positionY="45000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r9c16" positionX="80000" positionY="45000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r9c17" positionX="85000" positionY="45000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r9c18" positionX="90000" positionY="45000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r9c19" positionX="95000" positionY="45000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r10c0" positionX="0" positionY="50000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r10c1" positionX="5000" positionY="50000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r10c2" positionX="10000" positionY="50000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r10c3" positionX="15000" positionY="50000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r10c4" positionX="20000" positionY="50000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r10c5" positionX="25000" positionY="50000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r10c6" positionX="30000" positionY="50000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r10c7" positionX="35000" positionY="50000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r10c8" positionX="40000" positionY="50000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r10c9" positionX="45000" positionY="50000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r10c10" positionX="50000" positionY="50000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r10c11" positionX="55000" positionY="50000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r10c12" positionX="60000" positionY="50000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r10c13" positionX="65000" positionY="50000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r10c14" positionX="70000" positionY="50000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r10c15" positionX="75000" positionY="50000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r10c16" positionX="80000" positionY="50000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r10c17" positionX="85000" positionY="50000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r10c18" positionX="90000" positionY="50000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r10c19" positionX="95000" positionY="50000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r11c0" positionX="0" positionY="55000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r11c1" positionX="5000" positionY="55000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r11c2" positionX="10000" positionY="55000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r11c3" positionX="15000" positionY="55000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r11c4" positionX="20000" positionY="55000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r11c5" positionX="25000" positionY="55000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r11c6" positionX="30000" positionY="55000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r11c7" positionX="35000" positionY="55000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r11c8" positionX="40000" positionY="55000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r11c9" positionX="45000" positionY="55000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r11c10" positionX="50000" positionY="55000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r11c11" positionX="55000" positionY="55000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r11c12" positionX="60000" positionY="55000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r11c13" positionX="65000" positionY="55000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r11c14" positionX="70000" positionY="55000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r11c15" positionX="75000" positionY="55000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r11c16" positionX="80000" positionY="55000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r11c17" positionX="85000" positionY="55000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r11c18" positionX="90000" positionY="55000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r11c19" positionX="95000" positionY="55000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r12c0" positionX="0" positionY="60000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r12c1" positionX="5000" positionY="60000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r12c2" positionX="10000" positionY="60000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r12c3" positionX="15000" positionY="60000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r12c4" positionX="20000" positionY="60000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r12c5" positionX="25000" positionY="60000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r12c6" positionX="30000" positionY="60000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r12c7" positionX="35000" positionY="60000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r12c8" positionX="40000" positionY="60000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r12c9" positionX="45000" positionY="60000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r12c10" positionX="50000" positionY="60000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r12c11" positionX="55000" positionY="60000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r12c12" positionX="60000" positionY="60000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r12c13" positionX="65000" positionY="60000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r12c14" positionX="70000" positionY="60000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r12c15" positionX="75000" positionY="60000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r12c16" positionX="80000" positionY="60000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r12c17" positionX="85000" positionY="60000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r12c18" positionX="90000" positionY="60000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r12c19" positionX="95000" positionY="60000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r13c0" positionX="0" positionY="65000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r13c1" positionX="5000" positionY="65000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r13c2" positionX="10000" positionY="65000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r13c3" positionX="15000" positionY="65000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r13c4" positionX="20000" positionY="65000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r13c5" positionX="25000" positionY="65000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r13c6" positionX="30000" positionY="65000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r13c7" positionX="35000" positionY="65000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r13c8" positionX="40000" positionY="65000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r13c9" positionX="45000" positionY="65000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r13c10" positionX="50000" positionY="65000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r13c11" positionX="55000" positionY="65000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r13c12" positionX="60000" positionY="65000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r13c13" positionX="65000" positionY="65000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r13c14" positionX="70000" positionY="65000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r13c15" positionX="75000" positionY="65000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r13c16" positionX="80000" positionY="65000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r13c17" positionX="85000" positionY="65000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r13c18" positionX="90000" positionY="65000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r13c19" positionX="95000" positionY="65000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r14c0" positionX="0" positionY="70000" positionZ="0" vehicleOrientationAngle="NaN" type="PARK_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r14c1" positionX="5000" positionY="70000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r14c2" positionX="10000" positionY="70000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r14c3" positionX="15000" positionY="70000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r14c4" positionX="20000" positionY="70000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r14c5" positionX="25000" positionY="70000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r14c6" positionX="30000" positionY="70000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r14c7" positionX="35000" positionY="70000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r14c8" positionX="40000" positionY="70000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r14c9" positionX="45000" positionY="70000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r14c10" positionX="50000" positionY="70000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r14c11" positionX="55000" positionY="70000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r14c12" positionX="60000" positionY="70000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r14c13" positionX="65000" positionY="70000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r14c14" positionX="70000" positionY="70000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r14c15" positionX="75000" positionY="70000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r14c16" positionX="80000" positionY="70000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r14c17" positionX="85000" positionY="70000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r14c18" positionX="90000" positionY="70000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="r14c19" positionX="95000" positionY="70000" positionZ="0" vehicleOrientationAngle="NaN" type="PARK_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="dock0" positionX="15000" positionY="-3000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="dock1" positionX="45000" positionY="-3000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="dock2" positionX="80000" positionY="-3000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="dock3" positionX="98000" positionY="20000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="dock4" positionX="98000" positionY="50000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="dock5" positionX="80000" positionY="73000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="dock6" positionX="50000" positionY="73000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="dock7" positionX="15000" positionY="73000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="dock8" positionX="-3000" positionY="50000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="dock9" positionX="-3000" positionY="20000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <path name="r0c0 --- r0c1" sourcePoint="r0c0" destinationPoint="r0c1" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r0c0 --- r1c0" sourcePoint="r0c0" destinationPoint="r1c0" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c0 --- r0c0" sourcePoint="r1c0" destinationPoint="r0c0" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r0c1 --- r0c2" sourcePoint="r0c1" destinationPoint="r0c2" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r0c1 --- r1c1" sourcePoint="r0c1" destinationPoint="r1c1" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c1 --- r0c1" sourcePoint="r1c1" destinationPoint="r0c1" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r0c2 --- r0c3" sourcePoint="r0c2" destinationPoint="r0c3" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r0c2 --- r1c2" sourcePoint="r0c2" destinationPoint="r1c2" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c2 --- r0c2" sourcePoint="r1c2" destinationPoint="r0c2" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r0c3 --- r0c4" sourcePoint="r0c3" destinationPoint="r0c4" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r0c3 --- r1c3" sourcePoint="r0c3" destinationPoint="r1c3" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c3 --- r0c3" sourcePoint="r1c3" destinationPoint="r0c3" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r0c4 --- r0c5" sourcePoint="r0c4" destinationPoint="r0c5" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r0c4 --- r1c4" sourcePoint="r0c4" destinationPoint="r1c4" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c4 --- r0c4" sourcePoint="r1c4" destinationPoint="r0c4" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r0c5 --- r0c6" sourcePoint="r0c5" destinationPoint="r0c6" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r0c5 --- r1c5" sourcePoint="r0c5" destinationPoint="r1c5" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c5 --- r0c5" sourcePoint="r1c5" destinationPoint="r0c5" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r0c6 --- r0c7" sourcePoint="r0c6" destinationPoint="r0c7" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r0c6 --- r1c6" sourcePoint="r0c6" destinationPoint="r1c6" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c6 --- r0c6" sourcePoint="r1c6" destinationPoint="r0c6" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r0c7 --- r0c8" sourcePoint="r0c7" destinationPoint="r0c8" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r0c7 --- r1c7" sourcePoint="r0c7" destinationPoint="r1c7" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c7 --- r0c7" sourcePoint="r1c7" destinationPoint="r0c7" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r0c8 --- r0c9" sourcePoint="r0c8" destinationPoint="r0c9" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r0c8 --- r1c8" sourcePoint="r0c8" destinationPoint="r1c8" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c8 --- r0c8" sourcePoint="r1c8" destinationPoint="r0c8" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r0c9 --- r0c10" sourcePoint="r0c9" destinationPoint="r0c10" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r0c9 --- r1c9" sourcePoint="r0c9" destinationPoint="r1c9" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c9 --- r0c9" sourcePoint="r1c9" destinationPoint="r0c9" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r0c10 --- r0c11" sourcePoint="r0c10" destinationPoint="r0c11" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r0c10 --- r1c10" sourcePoint="r0c10" destinationPoint="r1c10" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c10 --- r0c10" sourcePoint="r1c10" destinationPoint="r0c10" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r0c11 --- r0c12" sourcePoint="r0c11" destinationPoint="r0c12" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r0c11 --- r1c11" sourcePoint="r0c11" destinationPoint="r1c11" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c11 --- r0c11" sourcePoint="r1c11" destinationPoint="r0c11" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r0c12 --- r0c13" sourcePoint="r0c12" destinationPoint="r0c13" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r0c12 --- r1c12" sourcePoint="r0c12" destinationPoint="r1c12" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c12 --- r0c12" sourcePoint="r1c12" destinationPoint="r0c12" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r0c13 --- r0c14" sourcePoint="r0c13" destinationPoint="r0c14" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r0c13 --- r1c13" sourcePoint="r0c13" destinationPoint="r1c13" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c13 --- r0c13" sourcePoint="r1c13" destinationPoint="r0c13" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r0c14 --- r0c15" sourcePoint="r0c14" destinationPoint="r0c15" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r0c14 --- r1c14" sourcePoint="r0c14" destinationPoint="r1c14" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c14 --- r0c14" sourcePoint="r1c14" destinationPoint="r0c14" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r0c15 --- r0c16" sourcePoint="r0c15" destinationPoint="r0c16" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r0c15 --- r1c15" sourcePoint="r0c15" destinationPoint="r1c15" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c15 --- r0c15" sourcePoint="r1c15" destinationPoint="r0c15" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r0c16 --- r0c17" sourcePoint="r0c16" destinationPoint="r0c17" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r0c16 --- r1c16" sourcePoint="r0c16" destinationPoint="r1c16" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c16 --- r0c16" sourcePoint="r1c16" destinationPoint="r0c16" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r0c17 --- r0c18" sourcePoint="r0c17" destinationPoint="r0c18" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r0c17 --- r1c17" sourcePoint="r0c17" destinationPoint="r1c17" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c17 --- r0c17" sourcePoint="r1c17" destinationPoint="r0c17" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r0c18 --- r0c19" sourcePoint="r0c18" destinationPoint="r0c19" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r0c18 --- r1c18" sourcePoint="r0c18" destinationPoint="r1c18" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c18 --- r0c18" sourcePoint="r1c18" destinationPoint="r0c18" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r0c19 --- r1c19" sourcePoint="r0c19" destinationPoint="r1c19" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c19 --- r0c19" sourcePoint="r1c19" destinationPoint="r0c19" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c0 --- r1c1" sourcePoint="r1c0" destinationPoint="r1c1" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c0 --- r2c0" sourcePoint="r1c0" destinationPoint="r2c0" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c0 --- r1c0" sourcePoint="r2c0" destinationPoint="r1c0" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c1 --- r1c2" sourcePoint="r1c1" destinationPoint="r1c2" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c1 --- r2c1" sourcePoint="r1c1" destinationPoint="r2c1" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c1 --- r1c1" sourcePoint="r2c1" destinationPoint="r1c1" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c2 --- r1c3" sourcePoint="r1c2" destinationPoint="r1c3" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c2 --- r2c2" sourcePoint="r1c2" destinationPoint="r2c2" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c2 --- r1c2" sourcePoint="r2c2" destinationPoint="r1c2" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c3 --- r1c4" sourcePoint="r1c3" destinationPoint="r1c4" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c3 --- r2c3" sourcePoint="r1c3" destinationPoint="r2c3" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c3 --- r1c3" sourcePoint="r2c3" destinationPoint="r1c3" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c4 --- r1c5" sourcePoint="r1c4" destinationPoint="r1c5" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c4 --- r2c4" sourcePoint="r1c4" destinationPoint="r2c4" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c4 --- r1c4" sourcePoint="r2c4" destinationPoint="r1c4" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c5 --- r1c6" sourcePoint="r1c5" destinationPoint="r1c6" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c5 --- r2c5" sourcePoint="r1c5" destinationPoint="r2c5" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c5 --- r1c5" sourcePoint="r2c5" destinationPoint="r1c5" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c6 --- r1c7" sourcePoint="r1c6" destinationPoint="r1c7" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c6 --- r2c6" sourcePoint="r1c6" destinationPoint="r2c6" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c6 --- r1c6" sourcePoint="r2c6" destinationPoint="r1c6" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c7 --- r1c8" sourcePoint="r1c7" destinationPoint="r1c8" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c7 --- r2c7" sourcePoint="r1c7" destinationPoint="r2c7" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c7 --- r1c7" sourcePoint="r2c7" destinationPoint="r1c7" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c8 --- r1c9" sourcePoint="r1c8" destinationPoint="r1c9" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c8 --- r2c8" sourcePoint="r1c8" destinationPoint="r2c8" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c8 --- r1c8" sourcePoint="r2c8" destinationPoint="r1c8" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c9 --- r1c10" sourcePoint="r1c9" destinationPoint="r1c10" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c9 --- r2c9" sourcePoint="r1c9" destinationPoint="r2c9" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c9 --- r1c9" sourcePoint="r2c9" destinationPoint="r1c9" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c10 --- r1c11" sourcePoint="r1c10" destinationPoint="r1c11" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c10 --- r2c10" sourcePoint="r1c10" destinationPoint="r2c10" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c10 --- r1c10" sourcePoint="r2c10" destinationPoint="r1c10" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c11 --- r1c12" sourcePoint="r1c11" destinationPoint="r1c12" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c11 --- r2c11" sourcePoint="r1c11" destinationPoint="r2c11" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c11 --- r1c11" sourcePoint="r2c11" destinationPoint="r1c11" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c12 --- r1c13" sourcePoint="r1c12" destinationPoint="r1c13" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c12 --- r2c12" sourcePoint="r1c12" destinationPoint="r2c12" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c12 --- r1c12" sourcePoint="r2c12" destinationPoint="r1c12" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c13 --- r1c14" sourcePoint="r1c13" destinationPoint="r1c14" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c13 --- r2c13" sourcePoint="r1c13" destinationPoint="r2c13" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c13 --- r1c13" sourcePoint="r2c13" destinationPoint="r1c13" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c14 --- r1c15" sourcePoint="r1c14" destinationPoint="r1c15" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c14 --- r2c14" sourcePoint="r1c14" destinationPoint="r2c14" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c14 --- r1c14" sourcePoint="r2c14" destinationPoint="r1c14" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c15 --- r1c16" sourcePoint="r1c15" destinationPoint="r1c16" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c15 --- r2c15" sourcePoint="r1c15" destinationPoint="r2c15" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c15 --- r1c15" sourcePoint="r2c15" destinationPoint="r1c15" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c16 --- r1c17" sourcePoint="r1c16" destinationPoint="r1c17" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c16 --- r2c16" sourcePoint="r1c16" destinationPoint="r2c16" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c16 --- r1c16" sourcePoint="r2c16" destinationPoint="r1c16" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c17 --- r1c18" sourcePoint="r1c17" destinationPoint="r1c18" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c17 --- r2c17" sourcePoint="r1c17" destinationPoint="r2c17" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c17 --- r1c17" sourcePoint="r2c17" destinationPoint="r1c17" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c18 --- r1c19" sourcePoint="r1c18" destinationPoint="r1c19" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c18 --- r2c18" sourcePoint="r1c18" destinationPoint="r2c18" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c18 --- r1c18" sourcePoint="r2c18" destinationPoint="r1c18" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r1c19 --- r2c19" sourcePoint="r1c19" destinationPoint="r2c19" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c19 --- r1c19" sourcePoint="r2c19" destinationPoint="r1c19" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c0 --- r2c1" sourcePoint="r2c0" destinationPoint="r2c1" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c0 --- r3c0" sourcePoint="r2c0" destinationPoint="r3c0" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c0 --- r2c0" sourcePoint="r3c0" destinationPoint="r2c0" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c1 --- r2c2" sourcePoint="r2c1" destinationPoint="r2c2" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c1 --- r3c1" sourcePoint="r2c1" destinationPoint="r3c1" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c1 --- r2c1" sourcePoint="r3c1" destinationPoint="r2c1" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c2 --- r2c3" sourcePoint="r2c2" destinationPoint="r2c3" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c2 --- r3c2" sourcePoint="r2c2" destinationPoint="r3c2" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c2 --- r2c2" sourcePoint="r3c2" destinationPoint="r2c2" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c3 --- r2c4" sourcePoint="r2c3" destinationPoint="r2c4" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c3 --- r3c3" sourcePoint="r2c3" destinationPoint="r3c3" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c3 --- r2c3" sourcePoint="r3c3" destinationPoint="r2c3" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c4 --- r2c5" sourcePoint="r2c4" destinationPoint="r2c5" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c4 --- r3c4" sourcePoint="r2c4" destinationPoint="r3c4" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c4 --- r2c4" sourcePoint="r3c4" destinationPoint="r2c4" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c5 --- r2c6" sourcePoint="r2c5" destinationPoint="r2c6" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c5 --- r3c5" sourcePoint="r2c5" destinationPoint="r3c5" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c5 --- r2c5" sourcePoint="r3c5" destinationPoint="r2c5" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c6 --- r2c7" sourcePoint="r2c6" destinationPoint="r2c7" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c6 --- r3c6" sourcePoint="r2c6" destinationPoint="r3c6" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c6 --- r2c6" sourcePoint="r3c6" destinationPoint="r2c6" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c7 --- r2c8" sourcePoint="r2c7" destinationPoint="r2c8" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c7 --- r3c7" sourcePoint="r2c7" destinationPoint="r3c7" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c7 --- r2c7" sourcePoint="r3c7" destinationPoint="r2c7" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c8 --- r2c9" sourcePoint="r2c8" destinationPoint="r2c9" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c8 --- r3c8" sourcePoint="r2c8" destinationPoint="r3c8" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c8 --- r2c8" sourcePoint="r3c8" destinationPoint="r2c8" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c9 --- r2c10" sourcePoint="r2c9" destinationPoint="r2c10" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c9 --- r3c9" sourcePoint="r2c9" destinationPoint="r3c9" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c9 --- r2c9" sourcePoint="r3c9" destinationPoint="r2c9" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c10 --- r2c11" sourcePoint="r2c10" destinationPoint="r2c11" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c10 --- r3c10" sourcePoint="r2c10" destinationPoint="r3c10" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c10 --- r2c10" sourcePoint="r3c10" destinationPoint="r2c10" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c11 --- r2c12" sourcePoint="r2c11" destinationPoint="r2c12" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c11 --- r3c11" sourcePoint="r2c11" destinationPoint="r3c11" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c11 --- r2c11" sourcePoint="r3c11" destinationPoint="r2c11" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c12 --- r2c13" sourcePoint="r2c12" destinationPoint="r2c13" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c12 --- r3c12" sourcePoint="r2c12" destinationPoint="r3c12" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c12 --- r2c12" sourcePoint="r3c12" destinationPoint="r2c12" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c13 --- r2c14" sourcePoint="r2c13" destinationPoint="r2c14" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c13 --- r3c13" sourcePoint="r2c13" destinationPoint="r3c13" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c13 --- r2c13" sourcePoint="r3c13" destinationPoint="r2c13" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c14 --- r2c15" sourcePoint="r2c14" destinationPoint="r2c15" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c14 --- r3c14" sourcePoint="r2c14" destinationPoint="r3c14" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c14 --- r2c14" sourcePoint="r3c14" destinationPoint="r2c14" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c15 --- r2c16" sourcePoint="r2c15" destinationPoint="r2c16" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c15 --- r3c15" sourcePoint="r2c15" destinationPoint="r3c15" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c15 --- r2c15" sourcePoint="r3c15" destinationPoint="r2c15" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c16 --- r2c17" sourcePoint="r2c16" destinationPoint="r2c17" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c16 --- r3c16" sourcePoint="r2c16" destinationPoint="r3c16" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c16 --- r2c16" sourcePoint="r3c16" destinationPoint="r2c16" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c17 --- r2c18" sourcePoint="r2c17" destinationPoint="r2c18" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c17 --- r3c17" sourcePoint="r2c17" destinationPoint="r3c17" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c17 --- r2c17" sourcePoint="r3c17" destinationPoint="r2c17" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c18 --- r2c19" sourcePoint="r2c18" destinationPoint="r2c19" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c18 --- r3c18" sourcePoint="r2c18" destinationPoint="r3c18" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c18 --- r2c18" sourcePoint="r3c18" destinationPoint="r2c18" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r2c19 --- r3c19" sourcePoint="r2c19" destinationPoint="r3c19" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c19 --- r2c19" sourcePoint="r3c19" destinationPoint="r2c19" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c0 --- r3c1" sourcePoint="r3c0" destinationPoint="r3c1" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c0 --- r4c0" sourcePoint="r3c0" destinationPoint="r4c0" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c0 --- r3c0" sourcePoint="r4c0" destinationPoint="r3c0" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c1 --- r3c2" sourcePoint="r3c1" destinationPoint="r3c2" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c1 --- r4c1" sourcePoint="r3c1" destinationPoint="r4c1" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c1 --- r3c1" sourcePoint="r4c1" destinationPoint="r3c1" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c2 --- r3c3" sourcePoint="r3c2" destinationPoint="r3c3" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c2 --- r4c2" sourcePoint="r3c2" destinationPoint="r4c2" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c2 --- r3c2" sourcePoint="r4c2" destinationPoint="r3c2" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c3 --- r3c4" sourcePoint="r3c3" destinationPoint="r3c4" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c3 --- r4c3" sourcePoint="r3c3" destinationPoint="r4c3" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c3 --- r3c3" sourcePoint="r4c3" destinationPoint="r3c3" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c4 --- r3c5" sourcePoint="r3c4" destinationPoint="r3c5" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c4 --- r4c4" sourcePoint="r3c4" destinationPoint="r4c4" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c4 --- r3c4" sourcePoint="r4c4" destinationPoint="r3c4" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c5 --- r3c6" sourcePoint="r3c5" destinationPoint="r3c6" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c5 --- r4c5" sourcePoint="r3c5" destinationPoint="r4c5" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c5 --- r3c5" sourcePoint="r4c5" destinationPoint="r3c5" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c6 --- r3c7" sourcePoint="r3c6" destinationPoint="r3c7" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c6 --- r4c6" sourcePoint="r3c6" destinationPoint="r4c6" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c6 --- r3c6" sourcePoint="r4c6" destinationPoint="r3c6" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c7 --- r3c8" sourcePoint="r3c7" destinationPoint="r3c8" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c7 --- r4c7" sourcePoint="r3c7" destinationPoint="r4c7" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c7 --- r3c7" sourcePoint="r4c7" destinationPoint="r3c7" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c8 --- r3c9" sourcePoint="r3c8" destinationPoint="r3c9" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c8 --- r4c8" sourcePoint="r3c8" destinationPoint="r4c8" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c8 --- r3c8" sourcePoint="r4c8" destinationPoint="r3c8" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c9 --- r3c10" sourcePoint="r3c9" destinationPoint="r3c10" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c9 --- r4c9" sourcePoint="r3c9" destinationPoint="r4c9" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c9 --- r3c9" sourcePoint="r4c9" destinationPoint="r3c9" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c10 --- r3c11" sourcePoint="r3c10" destinationPoint="r3c11" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c10 --- r4c10" sourcePoint="r3c10" destinationPoint="r4c10" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c10 --- r3c10" sourcePoint="r4c10" destinationPoint="r3c10" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c11 --- r3c12" sourcePoint="r3c11" destinationPoint="r3c12" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c11 --- r4c11" sourcePoint="r3c11" destinationPoint="r4c11" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c11 --- r3c11" sourcePoint="r4c11" destinationPoint="r3c11" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c12 --- r3c13" sourcePoint="r3c12" destinationPoint="r3c13" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c12 --- r4c12" sourcePoint="r3c12" destinationPoint="r4c12" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c12 --- r3c12" sourcePoint="r4c12" destinationPoint="r3c12" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c13 --- r3c14" sourcePoint="r3c13" destinationPoint="r3c14" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c13 --- r4c13" sourcePoint="r3c13" destinationPoint="r4c13" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c13 --- r3c13" sourcePoint="r4c13" destinationPoint="r3c13" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c14 --- r3c15" sourcePoint="r3c14" destinationPoint="r3c15" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c14 --- r4c14" sourcePoint="r3c14" destinationPoint="r4c14" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c14 --- r3c14" sourcePoint="r4c14" destinationPoint="r3c14" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c15 --- r3c16" sourcePoint="r3c15" destinationPoint="r3c16" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c15 --- r4c15" sourcePoint="r3c15" destinationPoint="r4c15" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c15 --- r3c15" sourcePoint="r4c15" destinationPoint="r3c15" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c16 --- r3c17" sourcePoint="r3c16" destinationPoint="r3c17" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c16 --- r4c16" sourcePoint="r3c16" destinationPoint="r4c16" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c16 --- r3c16" sourcePoint="r4c16" destinationPoint="r3c16" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c17 --- r3c18" sourcePoint="r3c17" destinationPoint="r3c18" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c17 --- r4c17" sourcePoint="r3c17" destinationPoint="r4c17" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c17 --- r3c17" sourcePoint="r4c17" destinationPoint="r3c17" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c18 --- r3c19" sourcePoint="r3c18" destinationPoint="r3c19" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c18 --- r4c18" sourcePoint="r3c18" destinationPoint="r4c18" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c18 --- r3c18" sourcePoint="r4c18" destinationPoint="r3c18" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r3c19 --- r4c19" sourcePoint="r3c19" destinationPoint="r4c19" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c19 --- r3c19" sourcePoint="r4c19" destinationPoint="r3c19" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c0 --- r4c1" sourcePoint="r4c0" destinationPoint="r4c1" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c0 --- r5c0" sourcePoint="r4c0" destinationPoint="r5c0" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c0 --- r4c0" sourcePoint="r5c0" destinationPoint="r4c0" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c1 --- r4c2" sourcePoint="r4c1" destinationPoint="r4c2" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c1 --- r5c1" sourcePoint="r4c1" destinationPoint="r5c1" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c1 --- r4c1" sourcePoint="r5c1" destinationPoint="r4c1" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c2 --- r4c3" sourcePoint="r4c2" destinationPoint="r4c3" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c2 --- r5c2" sourcePoint="r4c2" destinationPoint="r5c2" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c2 --- r4c2" sourcePoint="r5c2" destinationPoint="r4c2" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c3 --- r4c4" sourcePoint="r4c3" destinationPoint="r4c4" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c3 --- r5c3" sourcePoint="r4c3" destinationPoint="r5c3" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c3 --- r4c3" sourcePoint="r5c3" destinationPoint="r4c3" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c4 --- r4c5" sourcePoint="r4c4" destinationPoint="r4c5" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c4 --- r5c4" sourcePoint="r4c4" destinationPoint="r5c4" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c4 --- r4c4" sourcePoint="r5c4" destinationPoint="r4c4" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c5 --- r4c6" sourcePoint="r4c5" destinationPoint="r4c6" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c5 --- r5c5" sourcePoint="r4c5" destinationPoint="r5c5" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c5 --- r4c5" sourcePoint="r5c5" destinationPoint="r4c5" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c6 --- r4c7" sourcePoint="r4c6" destinationPoint="r4c7" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c6 --- r5c6" sourcePoint="r4c6" destinationPoint="r5c6" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c6 --- r4c6" sourcePoint="r5c6" destinationPoint="r4c6" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c7 --- r4c8" sourcePoint="r4c7" destinationPoint="r4c8" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c7 --- r5c7" sourcePoint="r4c7" destinationPoint="r5c7" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c7 --- r4c7" sourcePoint="r5c7" destinationPoint="r4c7" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c8 --- r4c9" sourcePoint="r4c8" destinationPoint="r4c9" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c8 --- r5c8" sourcePoint="r4c8" destinationPoint="r5c8" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c8 --- r4c8" sourcePoint="r5c8" destinationPoint="r4c8" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c9 --- r4c10" sourcePoint="r4c9" destinationPoint="r4c10" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c9 --- r5c9" sourcePoint="r4c9" destinationPoint="r5c9" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c9 --- r4c9" sourcePoint="r5c9" destinationPoint="r4c9" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c10 --- r4c11" sourcePoint="r4c10" destinationPoint="r4c11" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c10 --- r5c10" sourcePoint="r4c10" destinationPoint="r5c10" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c10 --- r4c10" sourcePoint="r5c10" destinationPoint="r4c10" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c11 --- r4c12" sourcePoint="r4c11" destinationPoint="r4c12" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c11 --- r5c11" sourcePoint="r4c11" destinationPoint="r5c11" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c11 --- r4c11" sourcePoint="r5c11" destinationPoint="r4c11" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c12 --- r4c13" sourcePoint="r4c12" destinationPoint="r4c13" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c12 --- r5c12" sourcePoint="r4c12" destinationPoint="r5c12" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c12 --- r4c12" sourcePoint="r5c12" destinationPoint="r4c12" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c13 --- r4c14" sourcePoint="r4c13" destinationPoint="r4c14" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c13 --- r5c13" sourcePoint="r4c13" destinationPoint="r5c13" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c13 --- r4c13" sourcePoint="r5c13" destinationPoint="r4c13" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c14 --- r4c15" sourcePoint="r4c14" destinationPoint="r4c15" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c14 --- r5c14" sourcePoint="r4c14" destinationPoint="r5c14" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c14 --- r4c14" sourcePoint="r5c14" destinationPoint="r4c14" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c15 --- r4c16" sourcePoint="r4c15" destinationPoint="r4c16" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c15 --- r5c15" sourcePoint="r4c15" destinationPoint="r5c15" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c15 --- r4c15" sourcePoint="r5c15" destinationPoint="r4c15" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c16 --- r4c17" sourcePoint="r4c16" destinationPoint="r4c17" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c16 --- r5c16" sourcePoint="r4c16" destinationPoint="r5c16" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c16 --- r4c16" sourcePoint="r5c16" destinationPoint="r4c16" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c17 --- r4c18" sourcePoint="r4c17" destinationPoint="r4c18" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c17 --- r5c17" sourcePoint="r4c17" destinationPoint="r5c17" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c17 --- r4c17" sourcePoint="r5c17" destinationPoint="r4c17" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c18 --- r4c19" sourcePoint="r4c18" destinationPoint="r4c19" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c18 --- r5c18" sourcePoint="r4c18" destinationPoint="r5c18" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c18 --- r4c18" sourcePoint="r5c18" destinationPoint="r4c18" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c19 --- r5c19" sourcePoint="r4c19" destinationPoint="r5c19" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c19 --- r4c19" sourcePoint="r5c19" destinationPoint="r4c19" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c0 --- r5c1" sourcePoint="r5c0" destinationPoint="r5c1" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c0 --- r6c0" sourcePoint="r5c0" destinationPoint="r6c0" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c0 --- r5c0" sourcePoint="r6c0" destinationPoint="r5c0" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c1 --- r5c2" sourcePoint="r5c1" destinationPoint="r5c2" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c1 --- r6c1" sourcePoint="r5c1" destinationPoint="r6c1" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c1 --- r5c1" sourcePoint="r6c1" destinationPoint="r5c1" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c2 --- r5c3" sourcePoint="r5c2" destinationPoint="r5c3" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c2 --- r6c2" sourcePoint="r5c2" destinationPoint="r6c2" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c2 --- r5c2" sourcePoint="r6c2" destinationPoint="r5c2" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c3 --- r5c4" sourcePoint="r5c3" destinationPoint="r5c4" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c3 --- r6c3" sourcePoint="r5c3" destinationPoint="r6c3" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c3 --- r5c3" sourcePoint="r6c3" destinationPoint="r5c3" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c4 --- r5c5" sourcePoint="r5c4" destinationPoint="r5c5" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c4 --- r6c4" sourcePoint="r5c4" destinationPoint="r6c4" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c4 --- r5c4" sourcePoint="r6c4" destinationPoint="r5c4" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c5 --- r5c6" sourcePoint="r5c5" destinationPoint="r5c6" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c5 --- r6c5" sourcePoint="r5c5" destinationPoint="r6c5" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c5 --- r5c5" sourcePoint="r6c5" destinationPoint="r5c5" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c6 --- r5c7" sourcePoint="r5c6" destinationPoint="r5c7" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c6 --- r6c6" sourcePoint="r5c6" destinationPoint="r6c6" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c6 --- r5c6" sourcePoint="r6c6" destinationPoint="r5c6" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c7 --- r5c8" sourcePoint="r5c7" destinationPoint="r5c8" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c7 --- r6c7" sourcePoint="r5c7" destinationPoint="r6c7" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c7 --- r5c7" sourcePoint="r6c7" destinationPoint="r5c7" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c8 --- r5c9" sourcePoint="r5c8" destinationPoint="r5c9" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c8 --- r6c8" sourcePoint="r5c8" destinationPoint="r6c8" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c8 --- r5c8" sourcePoint="r6c8" destinationPoint="r5c8" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c9 --- r5c10" sourcePoint="r5c9" destinationPoint="r5c10" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c9 --- r6c9" sourcePoint="r5c9" destinationPoint="r6c9" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c9 --- r5c9" sourcePoint="r6c9" destinationPoint="r5c9" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c10 --- r5c11" sourcePoint="r5c10" destinationPoint="r5c11" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c10 --- r6c10" sourcePoint="r5c10" destinationPoint="r6c10" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c10 --- r5c10" sourcePoint="r6c10" destinationPoint="r5c10" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c11 --- r5c12" sourcePoint="r5c11" destinationPoint="r5c12" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c11 --- r6c11" sourcePoint="r5c11" destinationPoint="r6c11" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c11 --- r5c11" sourcePoint="r6c11" destinationPoint="r5c11" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c12 --- r5c13" sourcePoint="r5c12" destinationPoint="r5c13" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c12 --- r6c12" sourcePoint="r5c12" destinationPoint="r6c12" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c12 --- r5c12" sourcePoint="r6c12" destinationPoint="r5c12" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c13 --- r5c14" sourcePoint="r5c13" destinationPoint="r5c14" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c13 --- r6c13" sourcePoint="r5c13" destinationPoint="r6c13" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c13 --- r5c13" sourcePoint="r6c13" destinationPoint="r5c13" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c14 --- r5c15" sourcePoint="r5c14" destinationPoint="r5c15" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c14 --- r6c14" sourcePoint="r5c14" destinationPoint="r6c14" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c14 --- r5c14" sourcePoint="r6c14" destinationPoint="r5c14" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c15 --- r5c16" sourcePoint="r5c15" destinationPoint="r5c16" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c15 --- r6c15" sourcePoint="r5c15" destinationPoint="r6c15" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c15 --- r5c15" sourcePoint="r6c15" destinationPoint="r5c15" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c16 --- r5c17" sourcePoint="r5c16" destinationPoint="r5c17" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c16 --- r6c16" sourcePoint="r5c16" destinationPoint="r6c16" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c16 --- r5c16" sourcePoint="r6c16" destinationPoint="r5c16" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c17 --- r5c18" sourcePoint="r5c17" destinationPoint="r5c18" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c17 --- r6c17" sourcePoint="r5c17" destinationPoint="r6c17" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c17 --- r5c17" sourcePoint="r6c17" destinationPoint="r5c17" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c18 --- r5c19" sourcePoint="r5c18" destinationPoint="r5c19" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c18 --- r6c18" sourcePoint="r5c18" destinationPoint="r6c18" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c18 --- r5c18" sourcePoint="r6c18" destinationPoint="r5c18" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r5c19 --- r6c19" sourcePoint="r5c19" destinationPoint="r6c19" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c19 --- r5c19" sourcePoint="r6c19" destinationPoint="r5c19" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c0 --- r6c1" sourcePoint="r6c0" destinationPoint="r6c1" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c0 --- r7c0" sourcePoint="r6c0" destinationPoint="r7c0" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c0 --- r6c0" sourcePoint="r7c0" destinationPoint="r6c0" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c1 --- r6c2" sourcePoint="r6c1" destinationPoint="r6c2" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c1 --- r7c1" sourcePoint="r6c1" destinationPoint="r7c1" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c1 --- r6c1" sourcePoint="r7c1" destinationPoint="r6c1" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c2 --- r6c3" sourcePoint="r6c2" destinationPoint="r6c3" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c2 --- r7c2" sourcePoint="r6c2" destinationPoint="r7c2" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c2 --- r6c2" sourcePoint="r7c2" destinationPoint="r6c2" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c3 --- r6c4" sourcePoint="r6c3" destinationPoint="r6c4" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c3 --- r7c3" sourcePoint="r6c3" destinationPoint="r7c3" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c3 --- r6c3" sourcePoint="r7c3" destinationPoint="r6c3" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c4 --- r6c5" sourcePoint="r6c4" destinationPoint="r6c5" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c4 --- r7c4" sourcePoint="r6c4" destinationPoint="r7c4" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c4 --- r6c4" sourcePoint="r7c4" destinationPoint="r6c4" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c5 --- r6c6" sourcePoint="r6c5" destinationPoint="r6c6" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c5 --- r7c5" sourcePoint="r6c5" destinationPoint="r7c5" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c5 --- r6c5" sourcePoint="r7c5" destinationPoint="r6c5" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c6 --- r6c7" sourcePoint="r6c6" destinationPoint="r6c7" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c6 --- r7c6" sourcePoint="r6c6" destinationPoint="r7c6" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c6 --- r6c6" sourcePoint="r7c6" destinationPoint="r6c6" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c7 --- r6c8" sourcePoint="r6c7" destinationPoint="r6c8" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c7 --- r7c7" sourcePoint="r6c7" destinationPoint="r7c7" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c7 --- r6c7" sourcePoint="r7c7" destinationPoint="r6c7" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c8 --- r6c9" sourcePoint="r6c8" destinationPoint="r6c9" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c8 --- r7c8" sourcePoint="r6c8" destinationPoint="r7c8" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c8 --- r6c8" sourcePoint="r7c8" destinationPoint="r6c8" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c9 --- r6c10" sourcePoint="r6c9" destinationPoint="r6c10" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c9 --- r7c9" sourcePoint="r6c9" destinationPoint="r7c9" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c9 --- r6c9" sourcePoint="r7c9" destinationPoint="r6c9" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c10 --- r6c11" sourcePoint="r6c10" destinationPoint="r6c11" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c10 --- r7c10" sourcePoint="r6c10" destinationPoint="r7c10" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c10 --- r6c10" sourcePoint="r7c10" destinationPoint="r6c10" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c11 --- r6c12" sourcePoint="r6c11" destinationPoint="r6c12" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c11 --- r7c11" sourcePoint="r6c11" destinationPoint="r7c11" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c11 --- r6c11" sourcePoint="r7c11" destinationPoint="r6c11" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c12 --- r6c13" sourcePoint="r6c12" destinationPoint="r6c13" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c12 --- r7c12" sourcePoint="r6c12" destinationPoint="r7c12" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c12 --- r6c12" sourcePoint="r7c12" destinationPoint="r6c12" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c13 --- r6c14" sourcePoint="r6c13" destinationPoint="r6c14" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c13 --- r7c13" sourcePoint="r6c13" destinationPoint="r7c13" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c13 --- r6c13" sourcePoint="r7c13" destinationPoint="r6c13" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c14 --- r6c15" sourcePoint="r6c14" destinationPoint="r6c15" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c14 --- r7c14" sourcePoint="r6c14" destinationPoint="r7c14" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c14 --- r6c14" sourcePoint="r7c14" destinationPoint="r6c14" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c15 --- r6c16" sourcePoint="r6c15" destinationPoint="r6c16" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c15 --- r7c15" sourcePoint="r6c15" destinationPoint="r7c15" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c15 --- r6c15" sourcePoint="r7c15" destinationPoint="r6c15" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c16 --- r6c17" sourcePoint="r6c16" destinationPoint="r6c17" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c16 --- r7c16" sourcePoint="r6c16" destinationPoint="r7c16" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c16 --- r6c16" sourcePoint="r7c16" destinationPoint="r6c16" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c17 --- r6c18" sourcePoint="r6c17" destinationPoint="r6c18" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c17 --- r7c17" sourcePoint="r6c17" destinationPoint="r7c17" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c17 --- r6c17" sourcePoint="r7c17" destinationPoint="r6c17" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c18 --- r6c19" sourcePoint="r6c18" destinationPoint="r6c19" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c18 --- r7c18" sourcePoint="r6c18" destinationPoint="r7c18" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c18 --- r6c18" sourcePoint="r7c18" destinationPoint="r6c18" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r6c19 --- r7c19" sourcePoint="r6c19" destinationPoint="r7c19" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c19 --- r6c19" sourcePoint="r7c19" destinationPoint="r6c19" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c0 --- r7c1" sourcePoint="r7c0" destinationPoint="r7c1" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c0 --- r8c0" sourcePoint="r7c0" destinationPoint="r8c0" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c0 --- r7c0" sourcePoint="r8c0" destinationPoint="r7c0" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c1 --- r7c2" sourcePoint="r7c1" destinationPoint="r7c2" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c1 --- r8c1" sourcePoint="r7c1" destinationPoint="r8c1" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c1 --- r7c1" sourcePoint="r8c1" destinationPoint="r7c1" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c2 --- r7c3" sourcePoint="r7c2" destinationPoint="r7c3" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c2 --- r8c2" sourcePoint="r7c2" destinationPoint="r8c2" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c2 --- r7c2" sourcePoint="r8c2" destinationPoint="r7c2" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c3 --- r7c4" sourcePoint="r7c3" destinationPoint="r7c4" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c3 --- r8c3" sourcePoint="r7c3" destinationPoint="r8c3" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c3 --- r7c3" sourcePoint="r8c3" destinationPoint="r7c3" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c4 --- r7c5" sourcePoint="r7c4" destinationPoint="r7c5" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c4 --- r8c4" sourcePoint="r7c4" destinationPoint="r8c4" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c4 --- r7c4" sourcePoint="r8c4" destinationPoint="r7c4" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c5 --- r7c6" sourcePoint="r7c5" destinationPoint="r7c6" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c5 --- r8c5" sourcePoint="r7c5" destinationPoint="r8c5" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c5 --- r7c5" sourcePoint="r8c5" destinationPoint="r7c5" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c6 --- r7c7" sourcePoint="r7c6" destinationPoint="r7c7" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c6 --- r8c6" sourcePoint="r7c6" destinationPoint="r8c6" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c6 --- r7c6" sourcePoint="r8c6" destinationPoint="r7c6" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c7 --- r7c8" sourcePoint="r7c7" destinationPoint="r7c8" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c7 --- r8c7" sourcePoint="r7c7" destinationPoint="r8c7" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c7 --- r7c7" sourcePoint="r8c7" destinationPoint="r7c7" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c8 --- r7c9" sourcePoint="r7c8" destinationPoint="r7c9" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c8 --- r8c8" sourcePoint="r7c8" destinationPoint="r8c8" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c8 --- r7c8" sourcePoint="r8c8" destinationPoint="r7c8" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c9 --- r7c10" sourcePoint="r7c9" destinationPoint="r7c10" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="true">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c9 --- r8c9" sourcePoint="r7c9" destinationPoint="r8c9" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c9 --- r7c9" sourcePoint="r8c9" destinationPoint="r7c9" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c10 --- r7c11" sourcePoint="r7c10" destinationPoint="r7c11" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c10 --- r8c10" sourcePoint="r7c10" destinationPoint="r8c10" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c10 --- r7c10" sourcePoint="r8c10" destinationPoint="r7c10" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c11 --- r7c12" sourcePoint="r7c11" destinationPoint="r7c12" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c11 --- r8c11" sourcePoint="r7c11" destinationPoint="r8c11" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c11 --- r7c11" sourcePoint="r8c11" destinationPoint="r7c11" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c12 --- r7c13" sourcePoint="r7c12" destinationPoint="r7c13" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c12 --- r8c12" sourcePoint="r7c12" destinationPoint="r8c12" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c12 --- r7c12" sourcePoint="r8c12" destinationPoint="r7c12" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c13 --- r7c14" sourcePoint="r7c13" destinationPoint="r7c14" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c13 --- r8c13" sourcePoint="r7c13" destinationPoint="r8c13" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c13 --- r7c13" sourcePoint="r8c13" destinationPoint="r7c13" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c14 --- r7c15" sourcePoint="r7c14" destinationPoint="r7c15" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c14 --- r8c14" sourcePoint="r7c14" destinationPoint="r8c14" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c14 --- r7c14" sourcePoint="r8c14" destinationPoint="r7c14" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c15 --- r7c16" sourcePoint="r7c15" destinationPoint="r7c16" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c15 --- r8c15" sourcePoint="r7c15" destinationPoint="r8c15" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c15 --- r7c15" sourcePoint="r8c15" destinationPoint="r7c15" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c16 --- r7c17" sourcePoint="r7c16" destinationPoint="r7c17" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c16 --- r8c16" sourcePoint="r7c16" destinationPoint="r8c16" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c16 --- r7c16" sourcePoint="r8c16" destinationPoint="r7c16" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c17 --- r7c18" sourcePoint="r7c17" destinationPoint="r7c18" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c17 --- r8c17" sourcePoint="r7c17" destinationPoint="r8c17" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c17 --- r7c17" sourcePoint="r8c17" destinationPoint="r7c17" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c18 --- r7c19" sourcePoint="r7c18" destinationPoint="r7c19" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c18 --- r8c18" sourcePoint="r7c18" destinationPoint="r8c18" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c18 --- r7c18" sourcePoint="r8c18" destinationPoint="r7c18" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r7c19 --- r8c19" sourcePoint="r7c19" destinationPoint="r8c19" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c19 --- r7c19" sourcePoint="r8c19" destinationPoint="r7c19" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c0 --- r8c1" sourcePoint="r8c0" destinationPoint="r8c1" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c0 --- r9c0" sourcePoint="r8c0" destinationPoint="r9c0" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c0 --- r8c0" sourcePoint="r9c0" destinationPoint="r8c0" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c1 --- r8c2" sourcePoint="r8c1" destinationPoint="r8c2" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c1 --- r9c1" sourcePoint="r8c1" destinationPoint="r9c1" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c1 --- r8c1" sourcePoint="r9c1" destinationPoint="r8c1" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c2 --- r8c3" sourcePoint="r8c2" destinationPoint="r8c3" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c2 --- r9c2" sourcePoint="r8c2" destinationPoint="r9c2" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c2 --- r8c2" sourcePoint="r9c2" destinationPoint="r8c2" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c3 --- r8c4" sourcePoint="r8c3" destinationPoint="r8c4" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c3 --- r9c3" sourcePoint="r8c3" destinationPoint="r9c3" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c3 --- r8c3" sourcePoint="r9c3" destinationPoint="r8c3" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c4 --- r8c5" sourcePoint="r8c4" destinationPoint="r8c5" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c4 --- r9c4" sourcePoint="r8c4" destinationPoint="r9c4" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c4 --- r8c4" sourcePoint="r9c4" destinationPoint="r8c4" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c5 --- r8c6" sourcePoint="r8c5" destinationPoint="r8c6" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c5 --- r9c5" sourcePoint="r8c5" destinationPoint="r9c5" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c5 --- r8c5" sourcePoint="r9c5" destinationPoint="r8c5" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c6 --- r8c7" sourcePoint="r8c6" destinationPoint="r8c7" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c6 --- r9c6" sourcePoint="r8c6" destinationPoint="r9c6" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c6 --- r8c6" sourcePoint="r9c6" destinationPoint="r8c6" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c7 --- r8c8" sourcePoint="r8c7" destinationPoint="r8c8" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c7 --- r9c7" sourcePoint="r8c7" destinationPoint="r9c7" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c7 --- r8c7" sourcePoint="r9c7" destinationPoint="r8c7" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c8 --- r8c9" sourcePoint="r8c8" destinationPoint="r8c9" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c8 --- r9c8" sourcePoint="r8c8" destinationPoint="r9c8" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c8 --- r8c8" sourcePoint="r9c8" destinationPoint="r8c8" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c9 --- r8c10" sourcePoint="r8c9" destinationPoint="r8c10" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c9 --- r9c9" sourcePoint="r8c9" destinationPoint="r9c9" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c9 --- r8c9" sourcePoint="r9c9" destinationPoint="r8c9" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c10 --- r8c11" sourcePoint="r8c10" destinationPoint="r8c11" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c10 --- r9c10" sourcePoint="r8c10" destinationPoint="r9c10" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c10 --- r8c10" sourcePoint="r9c10" destinationPoint="r8c10" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c11 --- r8c12" sourcePoint="r8c11" destinationPoint="r8c12" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c11 --- r9c11" sourcePoint="r8c11" destinationPoint="r9c11" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c11 --- r8c11" sourcePoint="r9c11" destinationPoint="r8c11" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c12 --- r8c13" sourcePoint="r8c12" destinationPoint="r8c13" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c12 --- r9c12" sourcePoint="r8c12" destinationPoint="r9c12" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c12 --- r8c12" sourcePoint="r9c12" destinationPoint="r8c12" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c13 --- r8c14" sourcePoint="r8c13" destinationPoint="r8c14" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c13 --- r9c13" sourcePoint="r8c13" destinationPoint="r9c13" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c13 --- r8c13" sourcePoint="r9c13" destinationPoint="r8c13" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c14 --- r8c15" sourcePoint="r8c14" destinationPoint="r8c15" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c14 --- r9c14" sourcePoint="r8c14" destinationPoint="r9c14" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c14 --- r8c14" sourcePoint="r9c14" destinationPoint="r8c14" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c15 --- r8c16" sourcePoint="r8c15" destinationPoint="r8c16" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c15 --- r9c15" sourcePoint="r8c15" destinationPoint="r9c15" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c15 --- r8c15" sourcePoint="r9c15" destinationPoint="r8c15" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c16 --- r8c17" sourcePoint="r8c16" destinationPoint="r8c17" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c16 --- r9c16" sourcePoint="r8c16" destinationPoint="r9c16" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c16 --- r8c16" sourcePoint="r9c16" destinationPoint="r8c16" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c17 --- r8c18" sourcePoint="r8c17" destinationPoint="r8c18" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c17 --- r9c17" sourcePoint="r8c17" destinationPoint="r9c17" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c17 --- r8c17" sourcePoint="r9c17" destinationPoint="r8c17" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c18 --- r8c19" sourcePoint="r8c18" destinationPoint="r8c19" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c18 --- r9c18" sourcePoint="r8c18" destinationPoint="r9c18" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c18 --- r8c18" sourcePoint="r9c18" destinationPoint="r8c18" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r8c19 --- r9c19" sourcePoint="r8c19" destinationPoint="r9c19" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c19 --- r8c19" sourcePoint="r9c19" destinationPoint="r8c19" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c0 --- r9c1" sourcePoint="r9c0" destinationPoint="r9c1" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c0 --- r10c0" sourcePoint="r9c0" destinationPoint="r10c0" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c0 --- r9c0" sourcePoint="r10c0" destinationPoint="r9c0" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c1 --- r9c2" sourcePoint="r9c1" destinationPoint="r9c2" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c1 --- r10c1" sourcePoint="r9c1" destinationPoint="r10c1" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c1 --- r9c1" sourcePoint="r10c1" destinationPoint="r9c1" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c2 --- r9c3" sourcePoint="r9c2" destinationPoint="r9c3" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c2 --- r10c2" sourcePoint="r9c2" destinationPoint="r10c2" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c2 --- r9c2" sourcePoint="r10c2" destinationPoint="r9c2" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c3 --- r9c4" sourcePoint="r9c3" destinationPoint="r9c4" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c3 --- r10c3" sourcePoint="r9c3" destinationPoint="r10c3" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c3 --- r9c3" sourcePoint="r10c3" destinationPoint="r9c3" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c4 --- r9c5" sourcePoint="r9c4" destinationPoint="r9c5" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c4 --- r10c4" sourcePoint="r9c4" destinationPoint="r10c4" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c4 --- r9c4" sourcePoint="r10c4" destinationPoint="r9c4" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c5 --- r9c6" sourcePoint="r9c5" destinationPoint="r9c6" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c5 --- r10c5" sourcePoint="r9c5" destinationPoint="r10c5" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c5 --- r9c5" sourcePoint="r10c5" destinationPoint="r9c5" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c6 --- r9c7" sourcePoint="r9c6" destinationPoint="r9c7" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c6 --- r10c6" sourcePoint="r9c6" destinationPoint="r10c6" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c6 --- r9c6" sourcePoint="r10c6" destinationPoint="r9c6" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c7 --- r9c8" sourcePoint="r9c7" destinationPoint="r9c8" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c7 --- r10c7" sourcePoint="r9c7" destinationPoint="r10c7" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c7 --- r9c7" sourcePoint="r10c7" destinationPoint="r9c7" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c8 --- r9c9" sourcePoint="r9c8" destinationPoint="r9c9" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c8 --- r10c8" sourcePoint="r9c8" destinationPoint="r10c8" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c8 --- r9c8" sourcePoint="r10c8" destinationPoint="r9c8" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c9 --- r9c10" sourcePoint="r9c9" destinationPoint="r9c10" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c9 --- r10c9" sourcePoint="r9c9" destinationPoint="r10c9" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c9 --- r9c9" sourcePoint="r10c9" destinationPoint="r9c9" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c10 --- r9c11" sourcePoint="r9c10" destinationPoint="r9c11" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c10 --- r10c10" sourcePoint="r9c10" destinationPoint="r10c10" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c10 --- r9c10" sourcePoint="r10c10" destinationPoint="r9c10" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c11 --- r9c12" sourcePoint="r9c11" destinationPoint="r9c12" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c11 --- r10c11" sourcePoint="r9c11" destinationPoint="r10c11" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c11 --- r9c11" sourcePoint="r10c11" destinationPoint="r9c11" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c12 --- r9c13" sourcePoint="r9c12" destinationPoint="r9c13" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c12 --- r10c12" sourcePoint="r9c12" destinationPoint="r10c12" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c12 --- r9c12" sourcePoint="r10c12" destinationPoint="r9c12" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c13 --- r9c14" sourcePoint="r9c13" destinationPoint="r9c14" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c13 --- r10c13" sourcePoint="r9c13" destinationPoint="r10c13" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c13 --- r9c13" sourcePoint="r10c13" destinationPoint="r9c13" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c14 --- r9c15" sourcePoint="r9c14" destinationPoint="r9c15" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c14 --- r10c14" sourcePoint="r9c14" destinationPoint="r10c14" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c14 --- r9c14" sourcePoint="r10c14" destinationPoint="r9c14" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c15 --- r9c16" sourcePoint="r9c15" destinationPoint="r9c16" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c15 --- r10c15" sourcePoint="r9c15" destinationPoint="r10c15" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c15 --- r9c15" sourcePoint="r10c15" destinationPoint="r9c15" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c16 --- r9c17" sourcePoint="r9c16" destinationPoint="r9c17" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c16 --- r10c16" sourcePoint="r9c16" destinationPoint="r10c16" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c16 --- r9c16" sourcePoint="r10c16" destinationPoint="r9c16" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c17 --- r9c18" sourcePoint="r9c17" destinationPoint="r9c18" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c17 --- r10c17" sourcePoint="r9c17" destinationPoint="r10c17" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c17 --- r9c17" sourcePoint="r10c17" destinationPoint="r9c17" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c18 --- r9c19" sourcePoint="r9c18" destinationPoint="r9c19" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c18 --- r10c18" sourcePoint="r9c18" destinationPoint="r10c18" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c18 --- r9c18" sourcePoint="r10c18" destinationPoint="r9c18" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r9c19 --- r10c19" sourcePoint="r9c19" destinationPoint="r10c19" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c19 --- r9c19" sourcePoint="r10c19" destinationPoint="r9c19" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c0 --- r10c1" sourcePoint="r10c0" destinationPoint="r10c1" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c0 --- r11c0" sourcePoint="r10c0" destinationPoint="r11c0" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c0 --- r10c0" sourcePoint="r11c0" destinationPoint="r10c0" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c1 --- r10c2" sourcePoint="r10c1" destinationPoint="r10c2" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c1 --- r11c1" sourcePoint="r10c1" destinationPoint="r11c1" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c1 --- r10c1" sourcePoint="r11c1" destinationPoint="r10c1" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c2 --- r10c3" sourcePoint="r10c2" destinationPoint="r10c3" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c2 --- r11c2" sourcePoint="r10c2" destinationPoint="r11c2" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c2 --- r10c2" sourcePoint="r11c2" destinationPoint="r10c2" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c3 --- r10c4" sourcePoint="r10c3" destinationPoint="r10c4" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c3 --- r11c3" sourcePoint="r10c3" destinationPoint="r11c3" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c3 --- r10c3" sourcePoint="r11c3" destinationPoint="r10c3" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c4 --- r10c5" sourcePoint="r10c4" destinationPoint="r10c5" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c4 --- r11c4" sourcePoint="r10c4" destinationPoint="r11c4" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c4 --- r10c4" sourcePoint="r11c4" destinationPoint="r10c4" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c5 --- r10c6" sourcePoint="r10c5" destinationPoint="r10c6" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c5 --- r11c5" sourcePoint="r10c5" destinationPoint="r11c5" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c5 --- r10c5" sourcePoint="r11c5" destinationPoint="r10c5" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c6 --- r10c7" sourcePoint="r10c6" destinationPoint="r10c7" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c6 --- r11c6" sourcePoint="r10c6" destinationPoint="r11c6" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c6 --- r10c6" sourcePoint="r11c6" destinationPoint="r10c6" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c7 --- r10c8" sourcePoint="r10c7" destinationPoint="r10c8" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c7 --- r11c7" sourcePoint="r10c7" destinationPoint="r11c7" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c7 --- r10c7" sourcePoint="r11c7" destinationPoint="r10c7" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c8 --- r10c9" sourcePoint="r10c8" destinationPoint="r10c9" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c8 --- r11c8" sourcePoint="r10c8" destinationPoint="r11c8" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c8 --- r10c8" sourcePoint="r11c8" destinationPoint="r10c8" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c9 --- r10c10" sourcePoint="r10c9" destinationPoint="r10c10" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c9 --- r11c9" sourcePoint="r10c9" destinationPoint="r11c9" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c9 --- r10c9" sourcePoint="r11c9" destinationPoint="r10c9" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c10 --- r10c11" sourcePoint="r10c10" destinationPoint="r10c11" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c10 --- r11c10" sourcePoint="r10c10" destinationPoint="r11c10" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c10 --- r10c10" sourcePoint="r11c10" destinationPoint="r10c10" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c11 --- r10c12" sourcePoint="r10c11" destinationPoint="r10c12" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c11 --- r11c11" sourcePoint="r10c11" destinationPoint="r11c11" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c11 --- r10c11" sourcePoint="r11c11" destinationPoint="r10c11" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c12 --- r10c13" sourcePoint="r10c12" destinationPoint="r10c13" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c12 --- r11c12" sourcePoint="r10c12" destinationPoint="r11c12" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c12 --- r10c12" sourcePoint="r11c12" destinationPoint="r10c12" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c13 --- r10c14" sourcePoint="r10c13" destinationPoint="r10c14" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c13 --- r11c13" sourcePoint="r10c13" destinationPoint="r11c13" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c13 --- r10c13" sourcePoint="r11c13" destinationPoint="r10c13" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c14 --- r10c15" sourcePoint="r10c14" destinationPoint="r10c15" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c14 --- r11c14" sourcePoint="r10c14" destinationPoint="r11c14" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c14 --- r10c14" sourcePoint="r11c14" destinationPoint="r10c14" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c15 --- r10c16" sourcePoint="r10c15" destinationPoint="r10c16" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c15 --- r11c15" sourcePoint="r10c15" destinationPoint="r11c15" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c15 --- r10c15" sourcePoint="r11c15" destinationPoint="r10c15" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c16 --- r10c17" sourcePoint="r10c16" destinationPoint="r10c17" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c16 --- r11c16" sourcePoint="r10c16" destinationPoint="r11c16" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c16 --- r10c16" sourcePoint="r11c16" destinationPoint="r10c16" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c17 --- r10c18" sourcePoint="r10c17" destinationPoint="r10c18" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c17 --- r11c17" sourcePoint="r10c17" destinationPoint="r11c17" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c17 --- r10c17" sourcePoint="r11c17" destinationPoint="r10c17" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c18 --- r10c19" sourcePoint="r10c18" destinationPoint="r10c19" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c18 --- r11c18" sourcePoint="r10c18" destinationPoint="r11c18" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c18 --- r10c18" sourcePoint="r11c18" destinationPoint="r10c18" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c19 --- r11c19" sourcePoint="r10c19" destinationPoint="r11c19" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c19 --- r10c19" sourcePoint="r11c19" destinationPoint="r10c19" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c0 --- r11c1" sourcePoint="r11c0" destinationPoint="r11c1" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c0 --- r12c0" sourcePoint="r11c0" destinationPoint="r12c0" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c0 --- r11c0" sourcePoint="r12c0" destinationPoint="r11c0" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c1 --- r11c2" sourcePoint="r11c1" destinationPoint="r11c2" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c1 --- r12c1" sourcePoint="r11c1" destinationPoint="r12c1" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c1 --- r11c1" sourcePoint="r12c1" destinationPoint="r11c1" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c2 --- r11c3" sourcePoint="r11c2" destinationPoint="r11c3" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c2 --- r12c2" sourcePoint="r11c2" destinationPoint="r12c2" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c2 --- r11c2" sourcePoint="r12c2" destinationPoint="r11c2" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c3 --- r11c4" sourcePoint="r11c3" destinationPoint="r11c4" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c3 --- r12c3" sourcePoint="r11c3" destinationPoint="r12c3" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c3 --- r11c3" sourcePoint="r12c3" destinationPoint="r11c3" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c4 --- r11c5" sourcePoint="r11c4" destinationPoint="r11c5" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c4 --- r12c4" sourcePoint="r11c4" destinationPoint="r12c4" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c4 --- r11c4" sourcePoint="r12c4" destinationPoint="r11c4" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c5 --- r11c6" sourcePoint="r11c5" destinationPoint="r11c6" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c5 --- r12c5" sourcePoint="r11c5" destinationPoint="r12c5" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c5 --- r11c5" sourcePoint="r12c5" destinationPoint="r11c5" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c6 --- r11c7" sourcePoint="r11c6" destinationPoint="r11c7" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c6 --- r12c6" sourcePoint="r11c6" destinationPoint="r12c6" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c6 --- r11c6" sourcePoint="r12c6" destinationPoint="r11c6" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c7 --- r11c8" sourcePoint="r11c7" destinationPoint="r11c8" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c7 --- r12c7" sourcePoint="r11c7" destinationPoint="r12c7" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c7 --- r11c7" sourcePoint="r12c7" destinationPoint="r11c7" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c8 --- r11c9" sourcePoint="r11c8" destinationPoint="r11c9" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c8 --- r12c8" sourcePoint="r11c8" destinationPoint="r12c8" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c8 --- r11c8" sourcePoint="r12c8" destinationPoint="r11c8" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c9 --- r11c10" sourcePoint="r11c9" destinationPoint="r11c10" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c9 --- r12c9" sourcePoint="r11c9" destinationPoint="r12c9" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c9 --- r11c9" sourcePoint="r12c9" destinationPoint="r11c9" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c10 --- r11c11" sourcePoint="r11c10" destinationPoint="r11c11" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c10 --- r12c10" sourcePoint="r11c10" destinationPoint="r12c10" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c10 --- r11c10" sourcePoint="r12c10" destinationPoint="r11c10" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c11 --- r11c12" sourcePoint="r11c11" destinationPoint="r11c12" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c11 --- r12c11" sourcePoint="r11c11" destinationPoint="r12c11" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c11 --- r11c11" sourcePoint="r12c11" destinationPoint="r11c11" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c12 --- r11c13" sourcePoint="r11c12" destinationPoint="r11c13" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c12 --- r12c12" sourcePoint="r11c12" destinationPoint="r12c12" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c12 --- r11c12" sourcePoint="r12c12" destinationPoint="r11c12" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c13 --- r11c14" sourcePoint="r11c13" destinationPoint="r11c14" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c13 --- r12c13" sourcePoint="r11c13" destinationPoint="r12c13" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c13 --- r11c13" sourcePoint="r12c13" destinationPoint="r11c13" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c14 --- r11c15" sourcePoint="r11c14" destinationPoint="r11c15" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c14 --- r12c14" sourcePoint="r11c14" destinationPoint="r12c14" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c14 --- r11c14" sourcePoint="r12c14" destinationPoint="r11c14" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c15 --- r11c16" sourcePoint="r11c15" destinationPoint="r11c16" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c15 --- r12c15" sourcePoint="r11c15" destinationPoint="r12c15" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c15 --- r11c15" sourcePoint="r12c15" destinationPoint="r11c15" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c16 --- r11c17" sourcePoint="r11c16" destinationPoint="r11c17" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c16 --- r12c16" sourcePoint="r11c16" destinationPoint="r12c16" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c16 --- r11c16" sourcePoint="r12c16" destinationPoint="r11c16" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c17 --- r11c18" sourcePoint="r11c17" destinationPoint="r11c18" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c17 --- r12c17" sourcePoint="r11c17" destinationPoint="r12c17" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c17 --- r11c17" sourcePoint="r12c17" destinationPoint="r11c17" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c18 --- r11c19" sourcePoint="r11c18" destinationPoint="r11c19" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c18 --- r12c18" sourcePoint="r11c18" destinationPoint="r12c18" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c18 --- r11c18" sourcePoint="r12c18" destinationPoint="r11c18" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r11c19 --- r12c19" sourcePoint="r11c19" destinationPoint="r12c19" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c19 --- r11c19" sourcePoint="r12c19" destinationPoint="r11c19" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c0 --- r12c1" sourcePoint="r12c0" destinationPoint="r12c1" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c0 --- r13c0" sourcePoint="r12c0" destinationPoint="r13c0" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c0 --- r12c0" sourcePoint="r13c0" destinationPoint="r12c0" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c1 --- r12c2" sourcePoint="r12c1" destinationPoint="r12c2" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c1 --- r13c1" sourcePoint="r12c1" destinationPoint="r13c1" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c1 --- r12c1" sourcePoint="r13c1" destinationPoint="r12c1" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c2 --- r12c3" sourcePoint="r12c2" destinationPoint="r12c3" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c2 --- r13c2" sourcePoint="r12c2" destinationPoint="r13c2" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c2 --- r12c2" sourcePoint="r13c2" destinationPoint="r12c2" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c3 --- r12c4" sourcePoint="r12c3" destinationPoint="r12c4" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c3 --- r13c3" sourcePoint="r12c3" destinationPoint="r13c3" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c3 --- r12c3" sourcePoint="r13c3" destinationPoint="r12c3" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c4 --- r12c5" sourcePoint="r12c4" destinationPoint="r12c5" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c4 --- r13c4" sourcePoint="r12c4" destinationPoint="r13c4" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c4 --- r12c4" sourcePoint="r13c4" destinationPoint="r12c4" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c5 --- r12c6" sourcePoint="r12c5" destinationPoint="r12c6" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c5 --- r13c5" sourcePoint="r12c5" destinationPoint="r13c5" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c5 --- r12c5" sourcePoint="r13c5" destinationPoint="r12c5" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c6 --- r12c7" sourcePoint="r12c6" destinationPoint="r12c7" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c6 --- r13c6" sourcePoint="r12c6" destinationPoint="r13c6" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c6 --- r12c6" sourcePoint="r13c6" destinationPoint="r12c6" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c7 --- r12c8" sourcePoint="r12c7" destinationPoint="r12c8" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c7 --- r13c7" sourcePoint="r12c7" destinationPoint="r13c7" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c7 --- r12c7" sourcePoint="r13c7" destinationPoint="r12c7" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c8 --- r12c9" sourcePoint="r12c8" destinationPoint="r12c9" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c8 --- r13c8" sourcePoint="r12c8" destinationPoint="r13c8" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c8 --- r12c8" sourcePoint="r13c8" destinationPoint="r12c8" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c9 --- r12c10" sourcePoint="r12c9" destinationPoint="r12c10" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c9 --- r13c9" sourcePoint="r12c9" destinationPoint="r13c9" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c9 --- r12c9" sourcePoint="r13c9" destinationPoint="r12c9" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c10 --- r12c11" sourcePoint="r12c10" destinationPoint="r12c11" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c10 --- r13c10" sourcePoint="r12c10" destinationPoint="r13c10" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c10 --- r12c10" sourcePoint="r13c10" destinationPoint="r12c10" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c11 --- r12c12" sourcePoint="r12c11" destinationPoint="r12c12" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c11 --- r13c11" sourcePoint="r12c11" destinationPoint="r13c11" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c11 --- r12c11" sourcePoint="r13c11" destinationPoint="r12c11" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c12 --- r12c13" sourcePoint="r12c12" destinationPoint="r12c13" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c12 --- r13c12" sourcePoint="r12c12" destinationPoint="r13c12" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c12 --- r12c12" sourcePoint="r13c12" destinationPoint="r12c12" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c13 --- r12c14" sourcePoint="r12c13" destinationPoint="r12c14" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c13 --- r13c13" sourcePoint="r12c13" destinationPoint="r13c13" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c13 --- r12c13" sourcePoint="r13c13" destinationPoint="r12c13" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c14 --- r12c15" sourcePoint="r12c14" destinationPoint="r12c15" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c14 --- r13c14" sourcePoint="r12c14" destinationPoint="r13c14" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c14 --- r12c14" sourcePoint="r13c14" destinationPoint="r12c14" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c15 --- r12c16" sourcePoint="r12c15" destinationPoint="r12c16" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c15 --- r13c15" sourcePoint="r12c15" destinationPoint="r13c15" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c15 --- r12c15" sourcePoint="r13c15" destinationPoint="r12c15" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c16 --- r12c17" sourcePoint="r12c16" destinationPoint="r12c17" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c16 --- r13c16" sourcePoint="r12c16" destinationPoint="r13c16" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c16 --- r12c16" sourcePoint="r13c16" destinationPoint="r12c16" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c17 --- r12c18" sourcePoint="r12c17" destinationPoint="r12c18" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c17 --- r13c17" sourcePoint="r12c17" destinationPoint="r13c17" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c17 --- r12c17" sourcePoint="r13c17" destinationPoint="r12c17" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c18 --- r12c19" sourcePoint="r12c18" destinationPoint="r12c19" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c18 --- r13c18" sourcePoint="r12c18" destinationPoint="r13c18" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c18 --- r12c18" sourcePoint="r13c18" destinationPoint="r12c18" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r12c19 --- r13c19" sourcePoint="r12c19" destinationPoint="r13c19" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c19 --- r12c19" sourcePoint="r13c19" destinationPoint="r12c19" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c0 --- r13c1" sourcePoint="r13c0" destinationPoint="r13c1" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c0 --- r14c0" sourcePoint="r13c0" destinationPoint="r14c0" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r14c0 --- r13c0" sourcePoint="r14c0" destinationPoint="r13c0" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c1 --- r13c2" sourcePoint="r13c1" destinationPoint="r13c2" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c1 --- r14c1" sourcePoint="r13c1" destinationPoint="r14c1" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r14c1 --- r13c1" sourcePoint="r14c1" destinationPoint="r13c1" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c2 --- r13c3" sourcePoint="r13c2" destinationPoint="r13c3" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c2 --- r14c2" sourcePoint="r13c2" destinationPoint="r14c2" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r14c2 --- r13c2" sourcePoint="r14c2" destinationPoint="r13c2" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c3 --- r13c4" sourcePoint="r13c3" destinationPoint="r13c4" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c3 --- r14c3" sourcePoint="r13c3" destinationPoint="r14c3" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r14c3 --- r13c3" sourcePoint="r14c3" destinationPoint="r13c3" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c4 --- r13c5" sourcePoint="r13c4" destinationPoint="r13c5" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c4 --- r14c4" sourcePoint="r13c4" destinationPoint="r14c4" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r14c4 --- r13c4" sourcePoint="r14c4" destinationPoint="r13c4" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c5 --- r13c6" sourcePoint="r13c5" destinationPoint="r13c6" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c5 --- r14c5" sourcePoint="r13c5" destinationPoint="r14c5" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r14c5 --- r13c5" sourcePoint="r14c5" destinationPoint="r13c5" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c6 --- r13c7" sourcePoint="r13c6" destinationPoint="r13c7" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c6 --- r14c6" sourcePoint="r13c6" destinationPoint="r14c6" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r14c6 --- r13c6" sourcePoint="r14c6" destinationPoint="r13c6" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c7 --- r13c8" sourcePoint="r13c7" destinationPoint="r13c8" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c7 --- r14c7" sourcePoint="r13c7" destinationPoint="r14c7" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r14c7 --- r13c7" sourcePoint="r14c7" destinationPoint="r13c7" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c8 --- r13c9" sourcePoint="r13c8" destinationPoint="r13c9" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c8 --- r14c8" sourcePoint="r13c8" destinationPoint="r14c8" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r14c8 --- r13c8" sourcePoint="r14c8" destinationPoint="r13c8" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c9 --- r13c10" sourcePoint="r13c9" destinationPoint="r13c10" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c9 --- r14c9" sourcePoint="r13c9" destinationPoint="r14c9" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r14c9 --- r13c9" sourcePoint="r14c9" destinationPoint="r13c9" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c10 --- r13c11" sourcePoint="r13c10" destinationPoint="r13c11" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c10 --- r14c10" sourcePoint="r13c10" destinationPoint="r14c10" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r14c10 --- r13c10" sourcePoint="r14c10" destinationPoint="r13c10" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c11 --- r13c12" sourcePoint="r13c11" destinationPoint="r13c12" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c11 --- r14c11" sourcePoint="r13c11" destinationPoint="r14c11" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r14c11 --- r13c11" sourcePoint="r14c11" destinationPoint="r13c11" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c12 --- r13c13" sourcePoint="r13c12" destinationPoint="r13c13" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c12 --- r14c12" sourcePoint="r13c12" destinationPoint="r14c12" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r14c12 --- r13c12" sourcePoint="r14c12" destinationPoint="r13c12" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c13 --- r13c14" sourcePoint="r13c13" destinationPoint="r13c14" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c13 --- r14c13" sourcePoint="r13c13" destinationPoint="r14c13" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r14c13 --- r13c13" sourcePoint="r14c13" destinationPoint="r13c13" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c14 --- r13c15" sourcePoint="r13c14" destinationPoint="r13c15" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c14 --- r14c14" sourcePoint="r13c14" destinationPoint="r14c14" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r14c14 --- r13c14" sourcePoint="r14c14" destinationPoint="r13c14" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c15 --- r13c16" sourcePoint="r13c15" destinationPoint="r13c16" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c15 --- r14c15" sourcePoint="r13c15" destinationPoint="r14c15" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r14c15 --- r13c15" sourcePoint="r14c15" destinationPoint="r13c15" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c16 --- r13c17" sourcePoint="r13c16" destinationPoint="r13c17" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c16 --- r14c16" sourcePoint="r13c16" destinationPoint="r14c16" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r14c16 --- r13c16" sourcePoint="r14c16" destinationPoint="r13c16" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c17 --- r13c18" sourcePoint="r13c17" destinationPoint="r13c18" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c17 --- r14c17" sourcePoint="r13c17" destinationPoint="r14c17" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r14c17 --- r13c17" sourcePoint="r14c17" destinationPoint="r13c17" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c18 --- r13c19" sourcePoint="r13c18" destinationPoint="r13c19" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c18 --- r14c18" sourcePoint="r13c18" destinationPoint="r14c18" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r14c18 --- r13c18" sourcePoint="r14c18" destinationPoint="r13c18" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r13c19 --- r14c19" sourcePoint="r13c19" destinationPoint="r14c19" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r14c19 --- r13c19" sourcePoint="r14c19" destinationPoint="r13c19" length="5000" maxVelocity="900" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r14c0 --- r14c1" sourcePoint="r14c0" destinationPoint="r14c1" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r14c1 --- r14c2" sourcePoint="r14c1" destinationPoint="r14c2" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r14c2 --- r14c3" sourcePoint="r14c2" destinationPoint="r14c3" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r14c3 --- r14c4" sourcePoint="r14c3" destinationPoint="r14c4" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r14c4 --- r14c5" sourcePoint="r14c4" destinationPoint="r14c5" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r14c5 --- r14c6" sourcePoint="r14c5" destinationPoint="r14c6" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r14c6 --- r14c7" sourcePoint="r14c6" destinationPoint="r14c7" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r14c7 --- r14c8" sourcePoint="r14c7" destinationPoint="r14c8" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r14c8 --- r14c9" sourcePoint="r14c8" destinationPoint="r14c9" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r14c9 --- r14c10" sourcePoint="r14c9" destinationPoint="r14c10" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r14c10 --- r14c11" sourcePoint="r14c10" destinationPoint="r14c11" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r14c11 --- r14c12" sourcePoint="r14c11" destinationPoint="r14c12" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r14c12 --- r14c13" sourcePoint="r14c12" destinationPoint="r14c13" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r14c13 --- r14c14" sourcePoint="r14c13" destinationPoint="r14c14" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r14c14 --- r14c15" sourcePoint="r14c14" destinationPoint="r14c15" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r14c15 --- r14c16" sourcePoint="r14c15" destinationPoint="r14c16" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r14c16 --- r14c17" sourcePoint="r14c16" destinationPoint="r14c17" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r14c17 --- r14c18" sourcePoint="r14c17" destinationPoint="r14c18" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r14c18 --- r14c19" sourcePoint="r14c18" destinationPoint="r14c19" length="5000" maxVelocity="1000" maxReverseVelocity="700" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r0c3 --- dock0" sourcePoint="r0c3" destinationPoint="dock0" length="3000" maxVelocity="500" maxReverseVelocity="500" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r0c9 --- dock1" sourcePoint="r0c9" destinationPoint="dock1" length="3000" maxVelocity="500" maxReverseVelocity="500" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r0c16 --- dock2" sourcePoint="r0c16" destinationPoint="dock2" length="3000" maxVelocity="500" maxReverseVelocity="500" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c19 --- dock3" sourcePoint="r4c19" destinationPoint="dock3" length="3000" maxVelocity="500" maxReverseVelocity="500" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c19 --- dock4" sourcePoint="r10c19" destinationPoint="dock4" length="3000" maxVelocity="500" maxReverseVelocity="500" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r14c16 --- dock5" sourcePoint="r14c16" destinationPoint="dock5" length="3000" maxVelocity="500" maxReverseVelocity="500" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r14c10 --- dock6" sourcePoint="r14c10" destinationPoint="dock6" length="3000" maxVelocity="500" maxReverseVelocity="500" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r14c3 --- dock7" sourcePoint="r14c3" destinationPoint="dock7" length="3000" maxVelocity="500" maxReverseVelocity="500" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r10c0 --- dock8" sourcePoint="r10c0" destinationPoint="dock8" length="3000" maxVelocity="500" maxReverseVelocity="500" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="r4c0 --- dock9" sourcePoint="r4c0" destinationPoint="dock9" length="3000" maxVelocity="500" maxReverseVelocity="500" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <locationType name="Transfer station">
        <allowedOperation name="Load cargo"/>
        <locationTypeLayout locationRepresentation="LOAD_TRANSFER_GENERIC"/>
    </locationType>
    <location name="Station dock0" positionX="15000" positionY="-4000" positionZ="0" type="Transfer station" locked="false">
        <link point="dock0"/>
        <locationLayout labelOffsetX="-10" labelOffsetY="-20" locationRepresentation="DEFAULT" layerId="0"/>
    </location>
    <location name="Station dock1" positionX="45000" positionY="-4000" positionZ="0" type="Transfer station" locked="false">
        <link point="dock1"/>
        <locationLayout labelOffsetX="-10" labelOffsetY="-20" locationRepresentation="DEFAULT" layerId="0"/>
    </location>
    <location name="Station dock2" positionX="80000" positionY="-4000" positionZ="0" type="Transfer station" locked="false">
        <link point="dock2"/>
        <locationLayout labelOffsetX="-10" labelOffsetY="-20" locationRepresentation="DEFAULT" layerId="0"/>
    </location>
    <location name="Station dock3" positionX="98000" positionY="19000" positionZ="0" type="Transfer station" locked="false">
        <link point="dock3"/>
        <locationLayout labelOffsetX="-10" labelOffsetY="-20" locationRepresentation="DEFAULT" layerId="0"/>
    </location>
    <location name="Station dock4" positionX="98000" positionY="49000" positionZ="0" type="Transfer station" locked="false">
        <link point="dock4"/>
        <locationLayout labelOffsetX="-10" labelOffsetY="-20" locationRepresentation="DEFAULT" layerId="0"/>
    </location>
    <location name="Station dock5" positionX="80000" positionY="72000" positionZ="0" type="Transfer station" locked="false">
        <link point="dock5"/>
        <locationLayout labelOffsetX="-10" labelOffsetY="-20" locationRepresentation="DEFAULT" layerId="0"/>
    </location>
    <location name="Station dock6" positionX="50000" positionY="72000" positionZ="0" type="Transfer station" locked="false">
        <link point="dock6"/>
        <locationLayout labelOffsetX="-10" labelOffsetY="-20" locationRepresentation="DEFAULT" layerId="0"/>
    </location>
    <location name="Station dock7" positionX="15000" positionY="72000" positionZ="0" type="Transfer station" locked="false">
        <link point="dock7"/>
        <locationLayout labelOffsetX="-10" labelOffsetY="-20" locationRepresentation="DEFAULT" layerId="0"/>
    </location>
    <location name="Station dock8" positionX="-3000" positionY="49000" positionZ="0" type="Transfer station" locked="false">
        <link point="dock8"/>
        <locationLayout labelOffsetX="-10" labelOffsetY="-20" locationRepresentation="DEFAULT" layerId="0"/>
    </location>
    <location name="Station dock9" positionX="-3000" positionY="19000" positionZ="0" type="Transfer station" locked="false">
        <link point="dock9"/>
        <locationLayout labelOffsetX="-10" labelOffsetY="-20" locationRepresentation="DEFAULT" layerId="0"/>
    </location>
    <visualLayout name="VLayout-01" scaleX="50.0" scaleY="50.0">
        <layer id="0" ordinal="0" visible="true" name="Layer-01" groupId="0"/>
        <layerGroup id="0" name="Default layer group" visible="true"/>
    </visualLayout>
</model>
