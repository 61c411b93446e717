<!-- no <robot> element -->
<!-- expect: urdf_rejected at the file: urdfdom rejects the robot description: Could not find the 'robot' element in the xml file -->
<robt name="r"/>
