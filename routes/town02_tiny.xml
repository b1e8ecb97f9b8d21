<?xml version="1.0" encoding="UTF-8"?>
<routes>
  <route id="0" town="Town02">
    <waypoint x="98.250" y="103.424" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="98.250" y="53.424" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="1" town="Town02">
    <waypoint x="156.760" y="78.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="198.250" y="66.512" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="2" town="Town02">
    <waypoint x="98.250" y="50.311" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="91.583" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-179.663"/>
  </route>
  <route id="3" town="Town02">
    <waypoint x="101.750" y="38.814" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="115.542" y="78.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="4" town="Town02">
    <waypoint x="201.750" y="103.329" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="201.750" y="153.329" z="0.000" pitch="0.000" roll="0.000" yaw="91.321"/>
  </route>
  <route id="5" town="Town02">
    <waypoint x="135.532" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="85.532" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="6" town="Town02">
    <waypoint x="117.523" y="158.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="167.523" y="158.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="7" town="Town02">
    <waypoint x="-1.750" y="96.806" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="-1.750" y="46.806" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="8" town="Town02">
    <waypoint x="140.832" y="81.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="101.750" y="95.895" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="9" town="Town02">
    <waypoint x="57.633" y="158.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="107.633" y="158.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="10" town="Town02">
    <waypoint x="163.723" y="81.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="113.723" y="81.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="11" town="Town02">
    <waypoint x="145.367" y="81.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="98.250" y="72.286" z="0.000" pitch="0.000" roll="0.000" yaw="-93.204"/>
  </route>
  <route id="12" town="Town02">
    <waypoint x="138.148" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="101.750" y="18.580" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="13" town="Town02">
    <waypoint x="198.250" y="64.209" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="198.250" y="14.209" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="14" town="Town02">
    <waypoint x="1.750" y="39.195" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="1.750" y="89.195" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="15" town="Town02">
    <waypoint x="98.250" y="44.229" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="87.502" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="16" town="Town02">
    <waypoint x="140.923" y="161.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="90.923" y="161.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="17" town="Town02">
    <waypoint x="130.459" y="161.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="80.459" y="161.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="18" town="Town02">
    <waypoint x="-1.750" y="39.164" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="11.336" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="19" town="Town02">
    <waypoint x="101.750" y="104.427" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="101.750" y="152.427" z="0.000" pitch="0.000" roll="0.000" yaw="93.777"/>
  </route>
  <route id="20" town="Town02">
    <waypoint x="201.750" y="37.162" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="191.758" y="81.750" z="0.000" pitch="0.000" roll="0.000" yaw="178.953"/>
  </route>
  <route id="21" town="Town02">
    <waypoint x="146.180" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="193.180" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.724"/>
  </route>
  <route id="22" town="Town02">
    <waypoint x="119.671" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="101.750" y="37.057" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="23" town="Town02">
    <waypoint x="198.250" y="98.688" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="161.961" y="81.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="24" town="Town02">
    <waypoint x="101.750" y="35.511" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="101.750" y="87.511" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="25" town="Town02">
    <waypoint x="131.042" y="78.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="181.042" y="78.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="26" town="Town02">
    <waypoint x="101.750" y="60.740" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="101.750" y="110.740" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="27" town="Town02">
    <waypoint x="1.750" y="125.621" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="21.768" y="158.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="28" town="Town02">
    <waypoint x="1.750" y="87.780" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="1.750" y="137.780" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="29" town="Town02">
    <waypoint x="157.654" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="107.654" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="30" town="Town02">
    <waypoint x="162.519" y="161.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="112.519" y="161.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="31" town="Town02">
    <waypoint x="201.750" y="28.969" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="201.750" y="71.969" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="32" town="Town02">
    <waypoint x="198.250" y="145.845" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="198.250" y="95.845" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="33" town="Town02">
    <waypoint x="172.843" y="78.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="198.250" y="50.429" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="34" town="Town02">
    <waypoint x="198.250" y="28.240" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="172.093" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="35" town="Town02">
    <waypoint x="183.512" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="201.750" y="34.012" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="36" town="Town02">
    <waypoint x="125.179" y="81.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="101.750" y="111.549" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="37" town="Town02">
    <waypoint x="201.750" y="126.139" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="183.361" y="161.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="38" town="Town02">
    <waypoint x="37.281" y="161.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="-1.750" y="146.781" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="39" town="Town02">
    <waypoint x="101.750" y="11.253" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="101.750" y="61.253" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="40" town="Town02">
    <waypoint x="18.033" y="161.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="-1.750" y="127.533" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="41" town="Town02">
    <waypoint x="136.950" y="78.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="186.950" y="78.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="42" town="Town02">
    <waypoint x="-1.750" y="130.154" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="-1.750" y="82.154" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="43" town="Town02">
    <waypoint x="98.250" y="148.353" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="98.250" y="98.353" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="44" town="Town02">
    <waypoint x="201.750" y="120.921" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="188.580" y="161.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="45" town="Town02">
    <waypoint x="101.750" y="38.483" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="115.210" y="78.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="46" town="Town02">
    <waypoint x="141.711" y="78.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="191.711" y="78.250" z="0.000" pitch="0.000" roll="0.000" yaw="-0.854"/>
  </route>
  <route id="47" town="Town02">
    <waypoint x="127.990" y="161.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="98.250" y="136.909" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="48" town="Town02">
    <waypoint x="62.245" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="113.245" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="49" town="Town02">
    <waypoint x="101.750" y="32.994" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="109.722" y="78.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="50" town="Town02">
    <waypoint x="-1.750" y="72.632" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="-1.750" y="22.632" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="51" town="Town02">
    <waypoint x="86.166" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="36.166" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="52" town="Town02">
    <waypoint x="101.750" y="38.507" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="115.234" y="78.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="53" town="Town02">
    <waypoint x="1.750" y="61.320" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="1.750" y="111.320" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="54" town="Town02">
    <waypoint x="201.750" y="19.795" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="201.750" y="69.795" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="55" town="Town02">
    <waypoint x="1.750" y="114.874" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="11.021" y="158.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="56" town="Town02">
    <waypoint x="98.250" y="144.594" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="98.250" y="94.594" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="57" town="Town02">
    <waypoint x="185.673" y="161.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="135.673" y="161.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="58" town="Town02">
    <waypoint x="198.250" y="56.777" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="198.250" y="6.777" z="0.000" pitch="0.000" roll="0.000" yaw="-90.918"/>
  </route>
  <route id="59" town="Town02">
    <waypoint x="1.750" y="55.437" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="1.750" y="105.437" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="60" town="Town02">
    <waypoint x="-1.750" y="25.715" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="24.785" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="61" town="Town02">
    <waypoint x="201.750" y="116.389" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="193.111" y="161.750" z="0.000" pitch="0.000" roll="0.000" yaw="179.555"/>
  </route>
  <route id="62" town="Town02">
    <waypoint x="98.250" y="19.259" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="131.822" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="63" town="Town02">
    <waypoint x="141.617" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="191.617" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
</routes>
