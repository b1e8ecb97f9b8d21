<?xml version="1.0" encoding="UTF-8"?>
<routes>
  <route id="0" town="Town05">
    <waypoint x="394.660" y="5.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="314.660" y="5.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="245.250" y="42.068" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="245.250" y="152.068" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="194.970" y="221.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="125.250" y="262.279" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="121.750" y="311.800" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="1" town="Town05">
    <waypoint x="46.084" y="5.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="5.250" y="41.063" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="45.790" y="104.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="114.750" y="68.482" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="165.480" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="234.750" y="-52.729" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="383.763" y="-116.513" z="0.000" pitch="0.000" roll="0.000" yaw="20.236"/>
  </route>
  <route id="2" town="Town05">
    <waypoint x="390.876" y="104.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="481.750" y="151.838" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="434.721" y="221.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="314.721" y="221.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="194.721" y="221.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="118.250" y="178.280" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="75.031" y="115.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="5.250" y="151.697" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="43.424" y="214.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="3" town="Town05">
    <waypoint x="245.250" y="176.500" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="194.537" y="221.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="74.537" y="221.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="5.250" y="261.712" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="5.250" y="372.712" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="43.859" y="434.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="164.859" y="434.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="234.750" y="398.414" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="194.686" y="335.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="125.250" y="372.042" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="87.996" y="441.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="4" town="Town05">
    <waypoint x="474.750" y="182.672" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="474.750" y="67.672" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="435.524" y="5.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="314.524" y="5.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="194.524" y="5.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="74.524" y="5.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="5.250" y="40.623" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="45.350" y="104.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="121.750" y="151.313" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="165.562" y="214.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="241.750" y="261.524" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="241.750" y="299.524" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="5" town="Town05">
    <waypoint x="280.757" y="-132.745" z="0.000" pitch="0.000" roll="0.000" yaw="-174.324"/>
    <waypoint x="245.250" y="-88.013" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="285.714" y="-5.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="405.714" y="-5.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="481.750" y="41.089" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="481.750" y="152.089" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="481.750" y="262.089" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="434.470" y="331.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="365.250" y="371.779" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="405.506" y="434.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="474.750" y="399.347" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="474.750" y="288.347" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="474.750" y="231.347" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="6" town="Town05">
    <waypoint x="532.383" y="-10.577" z="0.000" pitch="0.000" roll="0.000" yaw="-133.199"/>
    <waypoint x="430.238" y="-88.344" z="0.000" pitch="0.000" roll="0.000" yaw="-152.175"/>
    <waypoint x="245.250" y="-87.917" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="284.811" y="-5.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="361.750" y="41.773" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="365.250" y="152.295" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="405.022" y="214.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="474.750" y="178.250" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="434.522" y="115.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="358.250" y="68.560" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="314.479" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="194.479" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="153.479" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="7" town="Town05">
    <waypoint x="279.151" y="104.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="405.151" y="104.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="474.750" y="68.122" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="435.975" y="5.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="365.250" y="41.753" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="314.285" y="111.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="245.250" y="151.964" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="285.692" y="214.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="361.750" y="261.654" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="361.750" y="371.654" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="405.735" y="438.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="478.250" y="398.765" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="478.250" y="287.765" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="535.676" y="218.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="630.293" y="251.105" z="0.000" pitch="0.000" roll="0.000" yaw="95.172"/>
  </route>
  <route id="8" town="Town05">
    <waypoint x="485.250" y="195.484" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="485.250" y="261.484" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="434.554" y="331.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="365.250" y="371.695" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="405.423" y="434.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="474.750" y="399.430" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="474.750" y="288.430" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="535.532" y="218.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="607.809" y="115.929" z="0.000" pitch="0.000" roll="0.000" yaw="-108.430"/>
    <waypoint x="429.717" y="-88.620" z="0.000" pitch="0.000" roll="0.000" yaw="-152.361"/>
    <waypoint x="129.481" y="-119.792" z="0.000" pitch="0.000" roll="0.000" yaw="164.694"/>
    <waypoint x="-77.989" y="20.307" z="0.000" pitch="0.000" roll="0.000" yaw="126.503"/>
  </route>
  <route id="9" town="Town05">
    <waypoint x="382.951" y="324.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="481.750" y="371.913" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="435.234" y="441.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="358.250" y="397.793" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="358.250" y="287.793" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="358.250" y="177.793" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="358.250" y="67.793" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="405.648" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="481.750" y="40.501" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="435.058" y="111.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="365.250" y="152.191" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="404.919" y="214.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="481.750" y="261.881" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="434.678" y="331.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="314.678" y="331.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="238.250" y="288.237" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="194.988" y="225.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="125.250" y="261.740" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="165.467" y="324.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="206.989" y="328.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
</routes>
