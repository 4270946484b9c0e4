<?xml version="1.0" ?>
<!-- A two-finger robot in GraspIt!'s format for the tests (same hand as ../two_finger.urdf).
     Chains at x = +-30 mm, y = +-10 mm; joint axes along -y (chain 0) and +y (chain 1), so that
     positive joint values flex each finger toward the palm's centre line. Proximal links 70 mm,
     distal 50 mm. theta offsets: 90 deg puts the proximal link along the approach (+z); the distal
     joint rests flexed 45 deg. Chain 1 writes its 90 deg as -270 in GraspIt!'s "+-" form. -->
<robot type="Hand">
    <palm>palm.xml</palm>
    <dof type="c">
        <defaultVelocity>1.0</defaultVelocity>
        <maxEffort>5.0e+7</maxEffort>
        <Kp>1.0e+9</Kp>
        <Kd>1.0e+5</Kd>
        <draggerScale>20</draggerScale>
    </dof>
    <chain>
        <transform>
            <translation>30 10 0</translation>
            <rotation>90 x</rotation>
        </transform>
        <joint type="Revolute">
            <theta>d0+90</theta>
            <d>0</d>
            <a>70</a>
            <alpha>0</alpha>
            <minValue>-40</minValue>
            <maxValue>100</maxValue>
            <viscousFriction>5.0e+7</viscousFriction>
            <springStiffness>250</springStiffness>
            <restValue>-0.6108652381980153</restValue>
        </joint>
        <joint type="Revolute">
            <theta>d0*0.6+45</theta>
            <d>0</d>
            <a>50</a>
            <alpha>0</alpha>
            <minValue>-45</minValue>
            <maxValue>65</maxValue>
            <springStiffness>150</springStiffness>
        </joint>
        <link dynamicJointType="Revolute">proximal.xml</link>
        <link dynamicJointType="Revolute">distal.xml</link>
    </chain>
    <chain>
        <transform>
            <translation>-30 -10 0</translation>
            <rotation>180 z</rotation>
            <rotation>90 x</rotation>
        </transform>
        <joint type="Revolute">
            <theta>d0+-270</theta>
            <d>0</d>
            <a>70</a>
            <alpha>0</alpha>
            <minValue>-40</minValue>
            <maxValue>100</maxValue>
            <springStiffness>250</springStiffness>
            <restValue>-0.6108652381980153</restValue>
        </joint>
        <joint type="Revolute">
            <theta>d0*0.6+45</theta>
            <d>0</d>
            <a>50</a>
            <alpha>0</alpha>
            <minValue>-45</minValue>
            <maxValue>65</maxValue>
            <springStiffness>150</springStiffness>
        </joint>
        <link dynamicJointType="Revolute">proximal.xml</link>
        <link dynamicJointType="Revolute">distal.xml</link>
    </chain>
    <approachDirection>
        <referenceLocation>0 0 0</referenceLocation>
        <direction>0 0 1</direction>
    </approachDirection>
</robot>
