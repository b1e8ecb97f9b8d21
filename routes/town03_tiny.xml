<?xml version="1.0" encoding="UTF-8"?>
<routes>
  <route id="0" town="Town03">
    <waypoint x="340.942" y="34.644" z="0.000" pitch="0.000" roll="0.000" yaw="-135.748"/>
    <waypoint x="305.250" y="20.239" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="1" town="Town03">
    <waypoint x="123.209" y="-5.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="151.750" y="24.916" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="2" town="Town03">
    <waypoint x="176.870" y="274.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="226.870" y="274.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="3" town="Town03">
    <waypoint x="173.126" y="151.314" z="0.000" pitch="0.000" roll="0.000" yaw="122.174"/>
    <waypoint x="130.416" y="156.616" z="0.000" pitch="0.000" roll="0.000" yaw="-133.642"/>
  </route>
  <route id="4" town="Town03">
    <waypoint x="263.762" y="5.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="213.762" y="5.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="5" town="Town03">
    <waypoint x="144.750" y="101.351" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="144.750" y="51.351" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="6" town="Town03">
    <waypoint x="144.750" y="73.631" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="144.750" y="23.631" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="7" town="Town03">
    <waypoint x="276.662" y="-5.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="324.491" y="7.660" z="0.000" pitch="0.000" roll="0.000" yaw="33.468"/>
  </route>
  <route id="8" town="Town03">
    <waypoint x="164.642" y="118.968" z="0.000" pitch="0.000" roll="0.000" yaw="32.174"/>
    <waypoint x="163.397" y="161.815" z="0.000" pitch="0.000" roll="0.000" yaw="147.826"/>
  </route>
  <route id="9" town="Town03">
    <waypoint x="24.691" y="-5.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="74.691" y="-5.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="10" town="Town03">
    <waypoint x="126.866" y="128.700" z="0.000" pitch="0.000" roll="0.000" yaw="-57.826"/>
    <waypoint x="144.750" y="85.930" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="11" town="Town03">
    <waypoint x="85.695" y="134.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="130.680" y="123.120" z="0.000" pitch="0.000" roll="0.000" yaw="-45.000"/>
  </route>
  <route id="12" town="Town03">
    <waypoint x="166.989" y="120.789" z="0.000" pitch="0.000" roll="0.000" yaw="45.000"/>
    <waypoint x="170.191" y="155.979" z="0.000" pitch="0.000" roll="0.000" yaw="127.971"/>
    <waypoint x="160.831" y="163.329" z="0.000" pitch="0.000" roll="0.000" yaw="157.308"/>
  </route>
  <route id="13" town="Town03">
    <waypoint x="155.250" y="81.630" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="170.845" y="125.061" z="0.000" pitch="0.000" roll="0.000" yaw="57.826"/>
  </route>
  <route id="14" town="Town03">
    <waypoint x="5.250" y="182.298" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="5.250" y="232.298" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="15" town="Town03">
    <waypoint x="-31.591" y="246.559" z="0.000" pitch="0.000" roll="0.000" yaw="52.136"/>
    <waypoint x="-5.250" y="252.864" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="16" town="Town03">
    <waypoint x="266.371" y="145.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="216.371" y="145.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="17" town="Town03">
    <waypoint x="215.834" y="274.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="265.834" y="274.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="18" town="Town03">
    <waypoint x="33.009" y="285.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="-1.750" y="260.100" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="19" town="Town03">
    <waypoint x="-23.178" y="256.530" z="0.000" pitch="0.000" roll="0.000" yaw="47.588"/>
    <waypoint x="-5.250" y="239.814" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="20" town="Town03">
    <waypoint x="294.750" y="76.504" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="298.250" y="25.982" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="21" town="Town03">
    <waypoint x="5.250" y="24.328" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="5.250" y="74.328" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="22" town="Town03">
    <waypoint x="69.479" y="274.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="119.479" y="274.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="23" town="Town03">
    <waypoint x="210.406" y="274.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="260.406" y="274.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="24" town="Town03">
    <waypoint x="39.456" y="134.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="89.456" y="134.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="25" town="Town03">
    <waypoint x="254.547" y="274.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="312.846" y="267.275" z="0.000" pitch="0.000" roll="0.000" yaw="-30.888"/>
  </route>
  <route id="26" town="Town03">
    <waypoint x="144.750" y="237.308" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="144.750" y="187.308" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="27" town="Town03">
    <waypoint x="161.300" y="116.866" z="0.000" pitch="0.000" roll="0.000" yaw="32.174"/>
    <waypoint x="166.628" y="159.572" z="0.000" pitch="0.000" roll="0.000" yaw="136.257"/>
  </route>
  <route id="28" town="Town03">
    <waypoint x="127.537" y="127.632" z="0.000" pitch="0.000" roll="0.000" yaw="-57.826"/>
    <waypoint x="170.384" y="124.328" z="0.000" pitch="0.000" roll="0.000" yaw="54.363"/>
  </route>
  <route id="29" town="Town03">
    <waypoint x="155.250" y="90.406" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="165.949" y="119.790" z="0.000" pitch="0.000" roll="0.000" yaw="37.745"/>
    <waypoint x="173.318" y="129.136" z="0.000" pitch="0.000" roll="0.000" yaw="67.051"/>
  </route>
  <route id="30" town="Town03">
    <waypoint x="155.250" y="74.608" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="166.111" y="119.911" z="0.000" pitch="0.000" roll="0.000" yaw="39.049"/>
  </route>
  <route id="31" town="Town03">
    <waypoint x="-25.792" y="21.137" z="0.000" pitch="0.000" roll="0.000" yaw="-47.696"/>
    <waypoint x="1.750" y="29.264" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="32" town="Town03">
    <waypoint x="5.250" y="234.946" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="-15.782" y="269.025" z="0.000" pitch="0.000" roll="0.000" yaw="-140.404"/>
  </route>
  <route id="33" town="Town03">
    <waypoint x="294.750" y="110.039" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="294.750" y="60.039" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="34" town="Town03">
    <waypoint x="173.134" y="151.300" z="0.000" pitch="0.000" roll="0.000" yaw="122.174"/>
    <waypoint x="130.428" y="156.628" z="0.000" pitch="0.000" roll="0.000" yaw="-133.743"/>
  </route>
  <route id="35" town="Town03">
    <waypoint x="155.250" y="43.774" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="155.250" y="93.774" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="36" town="Town03">
    <waypoint x="-5.250" y="108.300" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="-5.250" y="58.300" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="37" town="Town03">
    <waypoint x="173.134" y="151.300" z="0.000" pitch="0.000" roll="0.000" yaw="122.174"/>
    <waypoint x="155.250" y="194.070" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="38" town="Town03">
    <waypoint x="94.825" y="145.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="44.825" y="145.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="39" town="Town03">
    <waypoint x="252.056" y="5.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="202.056" y="5.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="40" town="Town03">
    <waypoint x="155.250" y="53.735" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="155.250" y="103.735" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="41" town="Town03">
    <waypoint x="172.826" y="151.790" z="0.000" pitch="0.000" roll="0.000" yaw="122.174"/>
    <waypoint x="130.019" y="156.219" z="0.000" pitch="0.000" roll="0.000" yaw="-130.032"/>
  </route>
  <route id="42" town="Town03">
    <waypoint x="134.154" y="160.274" z="0.000" pitch="0.000" roll="0.000" yaw="-138.226"/>
    <waypoint x="137.807" y="117.428" z="0.000" pitch="0.000" roll="0.000" yaw="-32.174"/>
  </route>
  <route id="43" town="Town03">
    <waypoint x="229.994" y="285.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="179.994" y="285.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="44" town="Town03">
    <waypoint x="155.250" y="42.132" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="155.250" y="92.132" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="45" town="Town03">
    <waypoint x="259.123" y="134.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="301.750" y="151.086" z="0.000" pitch="0.000" roll="0.000" yaw="86.293"/>
  </route>
  <route id="46" town="Town03">
    <waypoint x="221.869" y="274.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="271.869" y="274.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="47" town="Town03">
    <waypoint x="117.587" y="285.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="67.587" y="285.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="48" town="Town03">
    <waypoint x="129.839" y="285.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="79.839" y="285.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="49" town="Town03">
    <waypoint x="24.023" y="-5.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="74.023" y="-5.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="50" town="Town03">
    <waypoint x="172.632" y="152.099" z="0.000" pitch="0.000" roll="0.000" yaw="122.174"/>
    <waypoint x="129.785" y="155.941" z="0.000" pitch="0.000" roll="0.000" yaw="-127.683"/>
  </route>
  <route id="51" town="Town03">
    <waypoint x="130.568" y="123.232" z="0.000" pitch="0.000" roll="0.000" yaw="-45.000"/>
    <waypoint x="165.714" y="119.643" z="0.000" pitch="0.000" roll="0.000" yaw="35.960"/>
    <waypoint x="173.228" y="128.873" z="0.000" pitch="0.000" roll="0.000" yaw="64.001"/>
  </route>
  <route id="52" town="Town03">
    <waypoint x="200.188" y="5.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="155.250" y="13.540" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="53" town="Town03">
    <waypoint x="294.750" y="231.551" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="294.750" y="181.551" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="54" town="Town03">
    <waypoint x="144.750" y="87.561" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="148.250" y="37.039" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="55" town="Town03">
    <waypoint x="144.750" y="191.067" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="133.660" y="159.860" z="0.000" pitch="0.000" roll="0.000" yaw="-138.863"/>
    <waypoint x="126.864" y="151.298" z="0.000" pitch="0.000" roll="0.000" yaw="-116.420"/>
  </route>
  <route id="56" town="Town03">
    <waypoint x="41.597" y="285.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="-1.750" y="262.626" z="0.000" pitch="0.000" roll="0.000" yaw="-92.329"/>
  </route>
  <route id="57" town="Town03">
    <waypoint x="-5.250" y="171.659" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="-5.250" y="121.659" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="58" town="Town03">
    <waypoint x="88.186" y="285.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="37.665" y="281.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="59" town="Town03">
    <waypoint x="-5.250" y="220.991" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="-1.750" y="170.469" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="60" town="Town03">
    <waypoint x="235.441" y="145.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="185.441" y="145.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="61" town="Town03">
    <waypoint x="21.908" y="145.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="5.250" y="181.820" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="62" town="Town03">
    <waypoint x="240.385" y="145.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="190.385" y="145.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="63" town="Town03">
    <waypoint x="119.990" y="-5.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="151.750" y="21.811" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
</routes>
