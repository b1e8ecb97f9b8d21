<?xml version="1.0" encoding="UTF-8"?>
<routes>
  <route id="0" town="Town07">
    <waypoint x="-269.418" y="116.163" z="0.000" pitch="0.000" roll="0.000" yaw="143.611"/>
    <waypoint x="-186.933" y="174.079" z="0.000" pitch="0.000" roll="0.000" yaw="30.656"/>
    <waypoint x="-60.840" y="280.812" z="0.000" pitch="0.000" roll="0.000" yaw="49.937"/>
  </route>
  <route id="1" town="Town07">
    <waypoint x="137.373" y="-254.375" z="0.000" pitch="0.000" roll="0.000" yaw="-140.047"/>
    <waypoint x="62.997" y="-161.908" z="0.000" pitch="0.000" roll="0.000" yaw="115.341"/>
  </route>
  <route id="2" town="Town07">
    <waypoint x="4.860" y="55.489" z="0.000" pitch="0.000" roll="0.000" yaw="88.971"/>
    <waypoint x="-8.808" y="206.563" z="0.000" pitch="0.000" roll="0.000" yaw="101.512"/>
  </route>
  <route id="3" town="Town07">
    <waypoint x="-208.011" y="-224.201" z="0.000" pitch="0.000" roll="0.000" yaw="145.959"/>
    <waypoint x="-309.339" y="-38.629" z="0.000" pitch="0.000" roll="0.000" yaw="98.244"/>
  </route>
  <route id="4" town="Town07">
    <waypoint x="-240.522" y="146.789" z="0.000" pitch="0.000" roll="0.000" yaw="23.584"/>
    <waypoint x="-50.243" y="293.878" z="0.000" pitch="0.000" roll="0.000" yaw="52.046"/>
  </route>
  <route id="5" town="Town07">
    <waypoint x="-6.360" y="176.102" z="0.000" pitch="0.000" roll="0.000" yaw="-80.896"/>
    <waypoint x="1.515" y="43.544" z="0.000" pitch="0.000" roll="0.000" yaw="-92.181"/>
  </route>
  <route id="6" town="Town07">
    <waypoint x="12.442" y="-35.122" z="0.000" pitch="0.000" roll="0.000" yaw="108.110"/>
    <waypoint x="-159.464" y="-159.818" z="0.000" pitch="0.000" roll="0.000" yaw="-142.397"/>
  </route>
  <route id="7" town="Town07">
    <waypoint x="-21.566" y="-25.385" z="0.000" pitch="0.000" roll="0.000" yaw="-128.873"/>
    <waypoint x="-96.257" y="-106.025" z="0.000" pitch="0.000" roll="0.000" yaw="-136.682"/>
  </route>
  <route id="8" town="Town07">
    <waypoint x="221.966" y="21.544" z="0.000" pitch="0.000" roll="0.000" yaw="-3.192"/>
    <waypoint x="224.637" y="97.088" z="0.000" pitch="0.000" roll="0.000" yaw="105.806"/>
  </route>
  <route id="9" town="Town07">
    <waypoint x="-123.022" y="222.888" z="0.000" pitch="0.000" roll="0.000" yaw="-140.066"/>
    <waypoint x="-280.909" y="134.514" z="0.000" pitch="0.000" roll="0.000" yaw="-159.238"/>
  </route>
  <route id="10" town="Town07">
    <waypoint x="-263.732" y="-163.007" z="0.000" pitch="0.000" roll="0.000" yaw="121.957"/>
    <waypoint x="-309.417" y="-38.068" z="0.000" pitch="0.000" roll="0.000" yaw="97.948"/>
  </route>
  <route id="11" town="Town07">
    <waypoint x="-244.698" y="148.261" z="0.000" pitch="0.000" roll="0.000" yaw="-157.040"/>
    <waypoint x="-314.955" y="28.661" z="0.000" pitch="0.000" roll="0.000" yaw="-93.949"/>
  </route>
  <route id="12" town="Town07">
    <waypoint x="106.837" y="332.956" z="0.000" pitch="0.000" roll="0.000" yaw="-8.633"/>
    <waypoint x="312.014" y="265.108" z="0.000" pitch="0.000" roll="0.000" yaw="-9.576"/>
  </route>
  <route id="13" town="Town07">
    <waypoint x="-15.057" y="-22.056" z="0.000" pitch="0.000" roll="0.000" yaw="51.481"/>
    <waypoint x="4.641" y="91.563" z="0.000" pitch="0.000" roll="0.000" yaw="91.826"/>
  </route>
  <route id="14" town="Town07">
    <waypoint x="212.846" y="161.656" z="0.000" pitch="0.000" roll="0.000" yaw="-89.552"/>
    <waypoint x="248.706" y="34.293" z="0.000" pitch="0.000" roll="0.000" yaw="-58.459"/>
  </route>
  <route id="15" town="Town07">
    <waypoint x="334.006" y="46.848" z="0.000" pitch="0.000" roll="0.000" yaw="28.125"/>
    <waypoint x="445.933" y="146.118" z="0.000" pitch="0.000" roll="0.000" yaw="55.287"/>
  </route>
  <route id="16" town="Town07">
    <waypoint x="137.373" y="-254.375" z="0.000" pitch="0.000" roll="0.000" yaw="-140.047"/>
    <waypoint x="-22.643" y="-287.498" z="0.000" pitch="0.000" roll="0.000" yaw="176.502"/>
  </route>
  <route id="17" town="Town07">
    <waypoint x="254.933" y="-43.665" z="0.000" pitch="0.000" roll="0.000" yaw="-98.256"/>
    <waypoint x="110.251" y="-271.583" z="0.000" pitch="0.000" roll="0.000" yaw="-162.605"/>
  </route>
  <route id="18" town="Town07">
    <waypoint x="-194.934" y="-189.161" z="0.000" pitch="0.000" roll="0.000" yaw="34.474"/>
    <waypoint x="-19.090" y="-27.093" z="0.000" pitch="0.000" roll="0.000" yaw="51.093"/>
  </route>
  <route id="19" town="Town07">
    <waypoint x="-13.360" y="213.698" z="0.000" pitch="0.000" roll="0.000" yaw="-78.082"/>
    <waypoint x="1.663" y="90.781" z="0.000" pitch="0.000" roll="0.000" yaw="-88.177"/>
  </route>
  <route id="20" town="Town07">
    <waypoint x="-30.336" y="4.467" z="0.000" pitch="0.000" roll="0.000" yaw="-12.513"/>
    <waypoint x="-131.922" y="-137.739" z="0.000" pitch="0.000" roll="0.000" yaw="-139.905"/>
  </route>
  <route id="21" town="Town07">
    <waypoint x="-313.841" y="-26.723" z="0.000" pitch="0.000" roll="0.000" yaw="-84.020"/>
    <waypoint x="-221.929" y="-206.775" z="0.000" pitch="0.000" roll="0.000" yaw="31.844"/>
  </route>
  <route id="22" town="Town07">
    <waypoint x="211.342" y="291.449" z="0.000" pitch="0.000" roll="0.000" yaw="-35.065"/>
    <waypoint x="413.722" y="229.046" z="0.000" pitch="0.000" roll="0.000" yaw="-29.859"/>
  </route>
  <route id="23" town="Town07">
    <waypoint x="-74.191" y="18.978" z="0.000" pitch="0.000" roll="0.000" yaw="163.410"/>
    <waypoint x="-176.356" y="59.381" z="0.000" pitch="0.000" roll="0.000" yaw="153.333"/>
  </route>
  <route id="24" town="Town07">
    <waypoint x="222.558" y="283.102" z="0.000" pitch="0.000" roll="0.000" yaw="-38.157"/>
    <waypoint x="379.603" y="245.758" z="0.000" pitch="0.000" roll="0.000" yaw="-22.399"/>
  </route>
  <route id="25" town="Town07">
    <waypoint x="-256.165" y="106.692" z="0.000" pitch="0.000" roll="0.000" yaw="145.401"/>
    <waypoint x="-169.319" y="184.968" z="0.000" pitch="0.000" roll="0.000" yaw="33.033"/>
  </route>
  <route id="26" town="Town07">
    <waypoint x="216.234" y="287.937" z="0.000" pitch="0.000" roll="0.000" yaw="-36.870"/>
    <waypoint x="224.431" y="87.255" z="0.000" pitch="0.000" roll="0.000" yaw="-72.304"/>
  </route>
  <route id="27" town="Town07">
    <waypoint x="457.631" y="198.754" z="0.000" pitch="0.000" roll="0.000" yaw="-39.937"/>
    <waypoint x="413.255" y="110.857" z="0.000" pitch="0.000" roll="0.000" yaw="-133.798"/>
    <waypoint x="258.691" y="12.568" z="0.000" pitch="0.000" roll="0.000" yaw="-89.834"/>
  </route>
  <route id="28" town="Town07">
    <waypoint x="-23.402" y="265.114" z="0.000" pitch="0.000" roll="0.000" yaw="106.448"/>
    <waypoint x="-204.988" y="167.349" z="0.000" pitch="0.000" roll="0.000" yaw="-151.553"/>
  </route>
  <route id="29" town="Town07">
    <waypoint x="217.351" y="208.155" z="0.000" pitch="0.000" roll="0.000" yaw="-100.555"/>
    <waypoint x="247.330" y="-80.433" z="0.000" pitch="0.000" roll="0.000" yaw="-105.013"/>
  </route>
  <route id="30" town="Town07">
    <waypoint x="-200.384" y="-192.839" z="0.000" pitch="0.000" roll="0.000" yaw="33.816"/>
    <waypoint x="-101.474" y="-114.984" z="0.000" pitch="0.000" roll="0.000" yaw="42.524"/>
  </route>
  <route id="31" town="Town07">
    <waypoint x="-25.966" y="273.557" z="0.000" pitch="0.000" roll="0.000" yaw="107.422"/>
    <waypoint x="-204.833" y="167.433" z="0.000" pitch="0.000" roll="0.000" yaw="-151.553"/>
  </route>
</routes>
