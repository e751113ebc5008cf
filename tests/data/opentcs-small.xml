<?xml version="1.0" encoding="UTF-8" standalone="yes"?>
<!-- Written by hand after openTCS model-7.0.0.xsd (opentcs-common/src/main/resources/org/opentcs/util/persistence).
     Lengths in mm, velocities in mm/s. -->
<model version="7.0.0" name="robotraffic-small-plant">
    <point name="P1" positionX="0" positionY="0" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <outgoingPath name="P1 --- P2"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="P2" positionX="5000" positionY="0" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <outgoingPath name="P2 --- P3"/>
        <outgoingPath name="P2 --- P4"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="P3" positionX="7500" positionY="4000" positionZ="0" vehicleOrientationAngle="NaN" type="PARK_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="P4" positionX="10000" positionY="0" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <outgoingPath name="P4 --- P2"/>
        <outgoingPath name="P4 --- P3"/>
        <outgoingPath name="P4 --- P5"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <point name="P5" positionX="15000" positionY="0" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
    </point>
    <path name="P1 --- P2" sourcePoint="P1" destinationPoint="P2" length="5000" maxVelocity="1000" maxReverseVelocity="1000" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="P2 --- P4" sourcePoint="P2" destinationPoint="P4" length="5000" maxVelocity="500" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="P4 --- P2" sourcePoint="P4" destinationPoint="P2" length="5000" maxVelocity="500" maxReverseVelocity="0" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="P2 --- P3" sourcePoint="P2" destinationPoint="P3" length="4717" maxVelocity="800" maxReverseVelocity="0" locked="false">
        <property name="tcs:note" value="detour, driven forwards"/>
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="P4 --- P3" sourcePoint="P4" destinationPoint="P3" length="4717" maxVelocity="0" maxReverseVelocity="600" locked="false">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <path name="P4 --- P5" sourcePoint="P4" destinationPoint="P5" length="5200" maxVelocity="1000" maxReverseVelocity="1000" locked="false">
        <pathLayout connectionType="BEZIER" layerId="0">
            <controlPoint x="12500" y="1000"/>
        </pathLayout>
    </path>
    <path name="P1 --- P3" sourcePoint="P1" destinationPoint="P3" length="8500" maxVelocity="1000" maxReverseVelocity="1000" locked="true">
        <pathLayout connectionType="DIRECT" layerId="0"/>
    </path>
    <vehicle name="Vehicle-01" energyLevelCritical="30" energyLevelGood="90" energyLevelFullyRecharged="95" energyLevelSufficientlyRecharged="60" maxVelocity="1000" maxReverseVelocity="1000">
        <boundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
        <vehicleLayout color="#FF0000"/>
    </vehicle>
    <locationType name="Transfer station">
        <allowedOperation name="Load cargo"/>
        <allowedOperation name="Unload cargo"/>
        <locationTypeLayout locationRepresentation="LOAD_TRANSFER_GENERIC"/>
    </locationType>
    <location name="Goods in" positionX="-1000" positionY="-1000" positionZ="0" type="Transfer station" locked="false">
        <link point="P1"/>
        <locationLayout labelOffsetX="-10" labelOffsetY="-20" locationRepresentation="DEFAULT" layerId="0"/>
    </location>
    <location name="Goods out" positionX="16000" positionY="-1000" positionZ="0" type="Transfer station" locked="false">
        <link point="P5">
            <allowedOperation name="Unload cargo"/>
        </link>
        <locationLayout labelOffsetX="-10" labelOffsetY="-20" locationRepresentation="DEFAULT" layerId="0"/>
    </location>
    <block name="Block-01" type="SINGLE_VEHICLE_ONLY">
        <member name="P2 --- P4"/>
        <blockLayout color="#00FF00"/>
    </block>
    <visualLayout name="VLayout-01" scaleX="50.0" scaleY="50.0">
        <layer id="0" ordinal="0" visible="true" name="Layer-01" groupId="0"/>
        <layerGroup id="0" name="Default layer group" visible="true"/>
    </visualLayout>
</model>
