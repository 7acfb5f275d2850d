<?xml version="1.0" encoding="UTF-8"?>
<SSMLog>
    <conflict begin="3.10" end="63.00" ego="car_EN.0" foe="walk_EW.0" equipped="1">
        <minTTC time="48.70" position="1.73,8.64" value="1.13" speed="4.11" />
        <maxDRAC time="48.70" position="1.73,8.64" value="1.82" speed="4.11" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="20.10" position="10.36,7.64" value="2.10" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="5.10" end="8.30" ego="car_NE.0" foe="walk_SE.1" equipped="1">
        <minTTC time="5.30" position="8.00,-21.94" value="2.38" speed="9.80" />
        <maxDRAC time="5.30" position="8.00,-21.94" value="2.06" speed="9.80" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="6.90" position="8.00,-19.71" value="17.37" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="5.10" end="52.00" ego="car_WN.0" foe="walk_WN.1" equipped="0">
        <minTTC time="NA" position="NA" value="NA" speed="NA" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="51.00" position="0.27,7.36" value="1.40" />
        <minDistance time="49.10" position="-1.73,7.36" value="1.75" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="5.60" end="10.40" ego="car_SE.0" foe="walk_EN.1" equipped="0">
        <minTTC time="6.50" position="9.61,7.64" value="2.75" speed="7.37" />
        <maxDRAC time="6.60" position="9.47,7.64" value="1.25" speed="6.92" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="8.05" position="8.18,8.90" value="12.86" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="7.10" end="11.60" ego="car_SE.0" foe="walk_EN.0" equipped="0">
        <minTTC time="7.90" position="28.24,8.00" value="2.79" speed="7.26" />
        <maxDRAC time="7.90" position="28.24,8.00" value="1.30" speed="7.26" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="9.80" position="25.60,8.00" value="11.81" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="12.80" end="62.90" ego="car_EN.0" foe="walk_EW.1" equipped="1">
        <minTTC time="48.70" position="1.82,8.00" value="1.05" speed="4.11" />
        <maxDRAC time="48.70" position="1.82,8.00" value="1.95" speed="4.11" />
        <PET time="49.00" position="5.99,8.00" value="3.70" />
        <minDistance time="35.00" position="10.31,7.64" value="2.12" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="13.40" end="68.80" ego="car_WS.0" foe="walk_WE.2" equipped="1">
        <minTTC time="49.30" position="-0.43,-8.00" value="2.81" speed="3.84" />
        <maxDRAC time="49.30" position="-0.43,-8.00" value="0.68" speed="3.84" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="31.90" position="-21.92,-8.00" value="2.21" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="15.10" end="63.20" ego="car_EN.0" foe="walk_ES.3" equipped="1">
        <minTTC time="48.70" position="2.43,8.00" value="0.92" speed="4.11" />
        <maxDRAC time="48.70" position="2.43,8.00" value="2.24" speed="4.11" />
        <PET time="49.00" position="6.01,8.00" value="3.10" />
        <minDistance time="35.60" position="10.33,7.27" value="1.79" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="15.10" end="63.30" ego="car_EN.0" foe="walk_NE.3" equipped="1">
        <minTTC time="55.50" position="5.33,7.32" value="0.00" speed="0.00" />
        <maxDRAC time="48.60" position="-1.73,8.00" value="0.92" speed="3.85" />
        <PET time="55.50" position="5.33,7.32" value="0.00" />
        <minDistance time="56.00" position="6.03,7.24" value="-0.62" />
        <contact time="55.49" speed="0.00" sumoTime="55.62" sumoSpeed="0.00" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="15.10" end="76.60" ego="car_EW.0" foe="walk_NE.3" equipped="1">
        <minTTC time="58.50" position="8.79,6.53" value="1.74" speed="0.00" />
        <maxDRAC time="58.50" position="8.79,6.53" value="0.00" speed="0.00" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="59.30" position="10.37,6.36" value="0.85" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="15.40" end="52.20" ego="car_WN.0" foe="walk_EW.0" equipped="0">
        <minTTC time="49.30" position="1.73,8.64" value="0.00" speed="7.41" />
        <maxDRAC time="49.20" position="1.73,8.64" value="100.93" speed="7.15" />
        <PET time="49.30" position="1.73,8.64" value="0.00" />
        <minDistance time="49.40" position="1.73,8.64" value="-0.61" />
        <contact time="49.23" speed="7.24" sumoTime="49.24" sumoSpeed="7.25" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="15.40" end="76.70" ego="car_WS.0" foe="walk_ES.2" equipped="1">
        <minTTC time="54.30" position="-3.29,-8.02" value="2.60" speed="0.00" />
        <maxDRAC time="49.50" position="0.26,-8.00" value="0.23" speed="1.80" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="57.00" position="-6.75,-8.55" value="1.67" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="19.20" end="50.60" ego="car_WN.0" foe="walk_WN.0" equipped="0">
        <minTTC time="45.60" position="-7.52,-6.44" value="2.77" speed="1.45" />
        <maxDRAC time="45.50" position="-7.57,-6.58" value="0.13" speed="1.23" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="41.40" position="-9.93,-7.01" value="4.65" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="21.50" end="63.20" ego="car_EN.0" foe="walk_EW.4" equipped="1">
        <minTTC time="48.80" position="4.67,8.00" value="0.40" speed="3.53" />
        <maxDRAC time="48.70" position="4.67,8.00" value="5.01" speed="4.11" />
        <PET time="49.00" position="6.04,8.00" value="1.50" />
        <minDistance time="49.20" position="4.67,8.00" value="0.92" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="21.50" end="64.60" ego="car_EN.0" foe="walk_WN.1" equipped="1">
        <minTTC time="54.70" position="5.41,7.36" value="0.00" speed="0.00" />
        <maxDRAC time="48.50" position="-1.73,7.36" value="0.78" speed="3.59" />
        <PET time="54.70" position="5.41,7.36" value="0.00" />
        <minDistance time="55.20" position="6.11,7.36" value="-0.59" />
        <contact time="54.65" speed="0.00" sumoTime="54.75" sumoSpeed="0.00" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="22.40" end="63.20" ego="car_EN.0" foe="walk_EW.3" equipped="1">
        <minTTC time="45.70" position="9.64,7.32" value="2.97" speed="1.66" />
        <maxDRAC time="45.60" position="9.78,7.38" value="0.12" speed="1.45" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="49.72" position="6.00,8.64" value="0.53" />
        <brakeActivations value="1" times="48.71" />
    </conflict>
    <conflict begin="25.10" end="63.20" ego="car_EN.0" foe="walk_ES.5" equipped="1">
        <minTTC time="46.40" position="8.16,6.68" value="0.48" speed="2.19" />
        <maxDRAC time="48.80" position="3.79,8.64" value="2.49" speed="3.53" />
        <PET time="48.40" position="8.16,6.40" value="1.80" />
        <minDistance time="46.60" position="8.16,6.40" value="0.79" />
        <brakeActivations value="1" times="46.29" />
    </conflict>
    <conflict begin="25.10" end="63.30" ego="car_EN.0" foe="walk_NE.5" equipped="1">
        <minTTC time="55.80" position="5.82,8.00" value="0.00" speed="0.00" />
        <maxDRAC time="48.70" position="-1.73,8.64" value="1.07" speed="4.11" />
        <PET time="55.80" position="5.82,8.00" value="0.00" />
        <minDistance time="55.89" position="5.94,8.04" value="-0.06" />
        <contact time="55.79" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="25.10" end="76.60" ego="car_EW.0" foe="walk_NE.5" equipped="1">
        <minTTC time="58.50" position="9.15,7.06" value="2.00" speed="0.00" />
        <maxDRAC time="52.50" position="1.23,8.28" value="0.00" speed="0.00" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="59.20" position="10.30,7.00" value="1.43" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="25.10" end="52.10" ego="car_WN.0" foe="walk_NE.5" equipped="0">
        <minTTC time="NA" position="NA" value="NA" speed="NA" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="51.10" position="0.38,8.64" value="1.40" />
        <minDistance time="49.77" position="-1.44,8.64" value="1.81" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="25.10" end="66.50" ego="car_WS.0" foe="walk_WE.5" equipped="1">
        <minTTC time="49.30" position="-0.43,-8.64" value="2.89" speed="3.84" />
        <maxDRAC time="49.40" position="-0.29,-8.64" value="0.30" speed="2.82" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="25.10" position="-19.17,-8.00" value="2.21" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="25.40" end="74.00" ego="car_WS.0" foe="walk_WS.1" equipped="1">
        <minTTC time="52.30" position="-10.30,-7.01" value="1.26" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="53.00" position="-9.05,-7.12" value="0.84" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="25.60" end="115.60" ego="car_WS.0" foe="walk_SN.5" equipped="1">
        <minTTC time="49.10" position="8.64,-6.40" value="2.82" speed="5.88" />
        <maxDRAC time="49.10" position="8.64,-6.40" value="1.04" speed="5.88" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="90.86" position="8.64,-5.20" value="14.86" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="27.90" end="63.40" ego="car_EN.0" foe="walk_EW.2" equipped="1">
        <minTTC time="50.40" position="10.48,7.26" value="1.59" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="59.60" position="4.19,8.64" value="4.50" />
        <minDistance time="53.80" position="6.00,8.64" value="0.53" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="29.00" end="76.10" ego="car_WS.0" foe="walk_SW.0" equipped="1">
        <minTTC time="56.50" position="-8.87,-6.49" value="0.69" speed="0.00" />
        <maxDRAC time="49.30" position="0.43,-7.36" value="1.30" speed="3.84" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="56.50" position="-8.87,-6.49" value="0.18" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="29.70" end="77.00" ego="car_WS.0" foe="walk_SW.3" equipped="1">
        <minTTC time="54.40" position="-6.66,-6.72" value="0.00" speed="0.00" />
        <maxDRAC time="49.20" position="0.56,-6.72" value="1.87" speed="4.86" />
        <PET time="54.40" position="-6.66,-6.72" value="0.00" />
        <minDistance time="56.50" position="-8.57,-5.92" value="-0.45" />
        <contact time="54.39" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="1" times="56.94" />
    </conflict>
    <conflict begin="30.10" end="64.80" ego="car_EN.0" foe="walk_EN.2" equipped="1">
        <minTTC time="52.50" position="9.97,7.36" value="1.41" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="52.90" position="9.41,7.48" value="1.42" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="30.10" end="114.70" ego="car_WS.0" foe="walk_WN.6" equipped="1">
        <minTTC time="49.30" position="-1.29,-8.00" value="2.47" speed="3.84" />
        <maxDRAC time="49.30" position="-1.29,-8.00" value="0.78" speed="3.84" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="30.40" position="-21.88,-8.00" value="2.21" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="30.20" end="52.10" ego="car_WN.0" foe="walk_EW.1" equipped="0">
        <minTTC time="49.20" position="1.82,8.00" value="0.00" speed="7.15" />
        <maxDRAC time="49.10" position="1.82,8.00" value="62.11" speed="6.89" />
        <PET time="49.20" position="1.82,8.00" value="0.00" />
        <minDistance time="49.40" position="1.82,8.00" value="-0.44" />
        <contact time="49.15" speed="7.03" sumoTime="49.19" sumoSpeed="7.12" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="30.30" end="110.40" ego="car_WS.0" foe="walk_SN.4" equipped="1">
        <minTTC time="49.10" position="8.00,-6.40" value="2.71" speed="5.88" />
        <maxDRAC time="49.10" position="8.00,-6.40" value="1.08" speed="5.88" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="90.86" position="8.00,-5.20" value="14.22" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="30.80" end="52.10" ego="car_WN.0" foe="walk_ES.3" equipped="0">
        <minTTC time="49.00" position="2.43,8.00" value="0.19" speed="6.63" />
        <maxDRAC time="49.00" position="2.43,8.00" value="17.02" speed="6.63" />
        <PET time="50.10" position="2.15,8.00" value="0.40" />
        <minDistance time="49.71" position="2.43,8.00" value="0.17" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="33.20" end="60.10" ego="car_ES.0" foe="walk_SW.1" equipped="0">
        <minTTC time="53.70" position="-1.77,-7.36" value="1.26" speed="3.12" />
        <maxDRAC time="53.60" position="-1.63,-7.36" value="1.25" speed="3.26" />
        <PET time="56.30" position="-2.04,-7.36" value="2.40" />
        <minDistance time="54.20" position="-2.46,-7.36" value="2.34" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="33.60" end="51.40" ego="car_WE.0" foe="walk_SW.1" equipped="1">
        <minTTC time="47.40" position="7.20,-8.36" value="2.22" speed="5.02" />
        <maxDRAC time="47.40" position="7.20,-8.36" value="1.13" speed="5.02" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="49.00" position="4.77,-8.00" value="2.21" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="35.10" end="65.10" ego="car_EN.0" foe="walk_EN.7" equipped="1">
        <minTTC time="50.60" position="9.35,7.00" value="1.23" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="50.70" position="8.97,7.21" value="0.93" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="35.10" end="63.20" ego="car_EN.0" foe="walk_ES.7" equipped="1">
        <minTTC time="48.70" position="2.43,8.71" value="0.98" speed="4.11" />
        <maxDRAC time="48.70" position="2.43,8.71" value="2.09" speed="4.11" />
        <PET time="48.40" position="8.16,6.40" value="2.80" />
        <minDistance time="40.30" position="10.29,7.00" value="1.59" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="35.10" end="63.00" ego="car_EN.0" foe="walk_EW.7" equipped="1">
        <minTTC time="48.80" position="1.65,9.38" value="1.34" speed="3.53" />
        <maxDRAC time="48.80" position="1.65,9.38" value="1.31" speed="3.53" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="39.00" position="10.39,7.64" value="2.08" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="35.10" end="52.20" ego="car_WN.0" foe="walk_EW.7" equipped="0">
        <minTTC time="49.40" position="1.34,9.74" value="0.00" speed="7.67" />
        <maxDRAC time="49.30" position="1.48,9.69" value="53.39" speed="7.41" />
        <PET time="49.40" position="1.34,9.74" value="0.00" />
        <minDistance time="49.50" position="1.20,9.80" value="-0.69" />
        <contact time="49.37" speed="7.59" sumoTime="49.37" sumoSpeed="7.59" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="35.10" end="120.00" ego="car_WS.0" foe="walk_SW.6" equipped="1">
        <minTTC time="58.20" position="-7.55,-6.60" value="0.00" speed="0.00" />
        <maxDRAC time="49.30" position="2.17,-7.36" value="1.06" speed="3.84" />
        <PET time="58.20" position="-7.55,-6.60" value="0.00" />
        <minDistance time="58.60" position="-7.36,-6.40" value="-0.33" />
        <contact time="58.15" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="35.10" end="120.00" ego="car_WS.0" foe="walk_SW.7" equipped="1">
        <minTTC time="57.10" position="-8.00,-6.50" value="0.00" speed="0.00" />
        <maxDRAC time="49.30" position="1.30,-7.36" value="1.17" speed="3.84" />
        <PET time="57.10" position="-8.00,-6.50" value="0.00" />
        <minDistance time="57.20" position="-8.00,-6.40" value="-0.15" />
        <contact time="57.06" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="35.10" end="69.90" ego="car_WS.0" foe="walk_WS.7" equipped="1">
        <minTTC time="48.10" position="-10.39,-6.53" value="1.44" speed="4.10" />
        <maxDRAC time="47.30" position="-11.51,-7.34" value="0.40" speed="2.57" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="48.80" position="-9.42,-6.92" value="1.13" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="35.50" end="52.20" ego="car_WN.0" foe="walk_ES.7" equipped="0">
        <minTTC time="49.10" position="2.43,8.71" value="0.18" speed="6.89" />
        <maxDRAC time="49.10" position="2.43,8.71" value="19.17" speed="6.89" />
        <PET time="50.10" position="2.18,8.64" value="0.30" />
        <minDistance time="49.79" position="2.43,8.75" value="0.06" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="37.20" end="78.70" ego="car_WS.0" foe="walk_SW.2" equipped="1">
        <minTTC time="58.20" position="-7.72,-7.09" value="0.57" speed="0.00" />
        <maxDRAC time="49.40" position="1.53,-8.00" value="0.69" speed="2.82" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="59.10" position="-8.83,-6.51" value="0.19" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="38.70" end="92.50" ego="car_WS.0" foe="walk_WE.1" equipped="1">
        <minTTC time="63.70" position="-12.96,-7.77" value="2.98" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="66.30" position="-9.46,-7.62" value="1.44" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="38.90" end="52.10" ego="car_WN.0" foe="walk_EW.4" equipped="0">
        <minTTC time="48.50" position="4.67,8.00" value="0.80" speed="7.66" />
        <maxDRAC time="48.50" position="4.67,8.00" value="4.82" speed="7.66" />
        <PET time="51.50" position="2.20,8.27" value="1.80" />
        <minDistance time="49.78" position="4.59,8.04" value="2.32" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="39.20" end="78.90" ego="car_WS.0" foe="walk_SW.1" equipped="1">
        <minTTC time="49.30" position="4.35,-8.00" value="2.24" speed="3.84" />
        <maxDRAC time="49.30" position="4.35,-8.00" value="0.86" speed="3.84" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="59.30" position="-9.13,-7.07" value="0.81" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="39.50" end="52.20" ego="car_WN.0" foe="walk_ES.5" equipped="0">
        <minTTC time="48.70" position="3.79,8.64" value="0.64" speed="6.98" />
        <maxDRAC time="48.70" position="3.79,8.64" value="5.43" speed="6.98" />
        <PET time="50.80" position="2.29,8.64" value="1.10" />
        <minDistance time="49.83" position="3.64,8.64" value="1.30" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="40.10" end="52.80" ego="car_WN.0" foe="walk_EN.8" equipped="0">
        <minTTC time="48.60" position="8.00,12.53" value="1.72" speed="7.43" />
        <maxDRAC time="48.60" position="8.00,12.53" value="2.16" speed="7.43" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="49.97" position="8.00,14.43" value="5.41" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="40.10" end="52.10" ego="car_WN.0" foe="walk_EW.3" equipped="0">
        <minTTC time="48.40" position="6.13,8.64" value="0.99" speed="7.46" />
        <maxDRAC time="48.40" position="6.13,8.64" value="3.77" speed="7.46" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="49.88" position="5.79,8.64" value="3.44" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="40.10" end="77.40" ego="car_WS.0" foe="walk_WS.8" equipped="1">
        <minTTC time="53.70" position="-12.99,-7.75" value="2.97" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="56.30" position="-9.38,-7.64" value="1.43" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="41.90" end="52.20" ego="car_WN.0" foe="walk_ES.0" equipped="0">
        <minTTC time="48.40" position="8.23,8.26" value="1.22" speed="7.46" />
        <maxDRAC time="48.40" position="8.23,8.26" value="3.07" speed="7.46" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="49.95" position="6.06,9.28" value="3.63" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="42.20" end="82.40" ego="car_EN.1" foe="walk_EW.5" equipped="0">
        <minTTC time="NA" position="NA" value="NA" speed="NA" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="80.20" position="6.40,8.64" value="1.00" />
        <minDistance time="79.71" position="7.05,8.64" value="1.02" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="42.80" end="120.00" ego="car_EW.1" foe="walk_ES.1" equipped="0">
        <minTTC time="79.40" position="8.80,6.95" value="1.06" speed="4.55" />
        <maxDRAC time="79.40" position="8.80,6.95" value="2.16" speed="4.55" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="67.00" position="25.56,8.00" value="2.21" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="43.30" end="69.70" ego="car_NS.1" foe="walk_NE.3" equipped="1">
        <minTTC time="45.10" position="-6.26,8.00" value="0.90" speed="4.73" />
        <maxDRAC time="45.10" position="-6.26,8.00" value="2.62" speed="4.73" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="45.70" position="-5.43,8.00" value="3.16" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="43.30" end="69.70" ego="car_NS.1" foe="walk_NE.5" equipped="1">
        <minTTC time="45.10" position="-6.26,8.64" value="0.77" speed="4.73" />
        <maxDRAC time="45.10" position="-6.26,8.64" value="3.09" speed="4.73" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="45.70" position="-5.43,8.64" value="2.52" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="43.40" end="61.50" ego="car_ES.0" foe="walk_WS.7" equipped="0">
        <minTTC time="47.90" position="-10.67,-7.00" value="2.46" speed="4.61" />
        <maxDRAC time="47.90" position="-10.67,-7.00" value="0.94" speed="4.61" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="58.50" position="-7.36,-20.00" value="4.77" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="43.40" end="76.40" ego="car_NE.1" foe="walk_EW.7" equipped="1">
        <minTTC time="49.70" position="0.93,9.91" value="2.43" speed="0.00" />
        <maxDRAC time="49.20" position="1.62,9.63" value="0.00" speed="0.00" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="51.00" position="-0.88,9.92" value="1.24" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="43.40" end="72.00" ego="car_NE.1" foe="walk_NE.5" equipped="1">
        <minTTC time="45.50" position="-5.71,8.64" value="2.24" speed="1.86" />
        <maxDRAC time="45.60" position="-5.57,8.64" value="0.14" speed="0.84" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="48.00" position="-2.23,8.64" value="2.52" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="43.40" end="77.50" ego="car_NS.1" foe="walk_WN.1" equipped="1">
        <minTTC time="45.10" position="-6.26,7.36" value="1.04" speed="4.73" />
        <maxDRAC time="45.10" position="-6.26,7.36" value="2.28" speed="4.73" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="45.70" position="-5.43,7.36" value="3.80" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="43.50" end="72.00" ego="car_NE.1" foe="walk_NE.3" equipped="1">
        <minTTC time="45.50" position="-5.71,8.00" value="2.24" speed="1.86" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="48.00" position="-2.23,8.00" value="3.16" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="43.50" end="78.40" ego="car_NE.1" foe="walk_WN.1" equipped="1">
        <minTTC time="45.50" position="-5.71,7.36" value="2.24" speed="1.86" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="48.00" position="-2.23,7.36" value="3.80" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="43.80" end="70.20" ego="car_SN.1" foe="walk_SW.2" equipped="1">
        <minTTC time="45.60" position="6.81,-8.47" value="0.79" speed="7.14" />
        <maxDRAC time="45.70" position="6.67,-8.42" value="3.74" speed="6.12" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="46.60" position="5.42,-8.00" value="3.16" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.00" end="62.50" ego="car_ES.1" foe="walk_ES.2" equipped="1">
        <minTTC time="58.10" position="-7.16,-9.94" value="2.27" speed="4.61" />
        <maxDRAC time="58.10" position="-7.16,-9.94" value="1.01" speed="4.61" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="59.70" position="-6.72,-12.17" value="4.13" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.00" end="79.00" ego="car_SN.1" foe="walk_ES.2" equipped="1">
        <minTTC time="45.50" position="5.71,-8.00" value="0.79" speed="8.16" />
        <maxDRAC time="45.10" position="6.26,-8.00" value="7.13" speed="12.24" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="46.40" position="4.46,-8.00" value="3.16" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.00" end="67.60" ego="car_SN.1" foe="walk_SW.0" equipped="1">
        <minTTC time="45.40" position="5.85,-7.36" value="0.86" speed="9.18" />
        <maxDRAC time="45.10" position="6.26,-7.36" value="6.72" speed="12.24" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="46.40" position="4.46,-7.36" value="3.80" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.00" end="68.50" ego="car_SN.1" foe="walk_SW.3" equipped="1">
        <minTTC time="45.40" position="5.85,-6.72" value="0.93" speed="9.18" />
        <maxDRAC time="45.10" position="6.26,-6.72" value="6.36" speed="12.24" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="46.40" position="4.46,-6.72" value="4.44" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.10" end="95.50" ego="car_SN.1" foe="walk_SW.7" equipped="1">
        <minTTC time="45.70" position="6.30,-7.36" value="0.92" speed="6.12" />
        <maxDRAC time="45.70" position="6.30,-7.36" value="3.32" speed="6.12" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="46.40" position="5.33,-7.36" value="3.80" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.90" end="52.80" ego="car_SN.1" foe="walk_EN.8" equipped="1">
        <minTTC time="45.30" position="8.56,8.52" value="2.82" speed="10.20" />
        <maxDRAC time="45.40" position="8.46,8.62" value="1.57" speed="9.18" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="46.20" position="7.67,9.40" value="20.73" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.90" end="96.50" ego="car_SN.1" foe="walk_ES.5" equipped="1">
        <minTTC time="45.30" position="9.23,7.61" value="2.48" speed="10.20" />
        <maxDRAC time="45.40" position="9.08,7.63" value="1.82" speed="9.18" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="94.20" position="-9.28,7.06" value="13.09" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.90" end="68.10" ego="car_SN.1" foe="walk_EW.4" equipped="1">
        <minTTC time="45.30" position="8.73,7.28" value="2.46" speed="10.20" />
        <maxDRAC time="45.30" position="8.73,7.28" value="2.07" speed="10.20" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="47.90" position="5.48,8.00" value="19.16" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.90" end="120.00" ego="car_SW.1" foe="walk_ES.3" equipped="0">
        <minTTC time="45.70" position="6.29,8.00" value="2.66" speed="7.69" />
        <maxDRAC time="45.80" position="6.15,8.00" value="1.18" speed="6.79" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="-8.64,6.90" value="5.88" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.90" end="120.00" ego="car_SW.1" foe="walk_ES.7" equipped="0">
        <minTTC time="45.70" position="6.29,8.64" value="2.71" speed="7.69" />
        <maxDRAC time="45.70" position="6.29,8.64" value="1.42" speed="7.69" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="-8.00,6.90" value="5.58" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.90" end="68.90" ego="car_SW.1" foe="walk_EW.1" equipped="0">
        <minTTC time="45.50" position="5.71,8.00" value="2.31" speed="9.49" />
        <maxDRAC time="45.50" position="5.71,8.00" value="2.05" speed="9.49" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="48.00" position="2.23,8.00" value="18.16" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.00" end="110.70" ego="car_SE.1" foe="walk_SN.1" equipped="1">
        <minTTC time="47.20" position="7.30,-11.28" value="2.98" speed="3.90" />
        <maxDRAC time="47.20" position="7.30,-11.28" value="0.65" speed="3.90" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="47.60" position="7.28,-10.72" value="7.43" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.00" end="68.80" ego="car_SW.1" foe="walk_EW.0" equipped="0">
        <minTTC time="45.40" position="5.85,8.64" value="2.34" speed="10.39" />
        <maxDRAC time="45.50" position="5.71,8.64" value="2.00" speed="9.49" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="48.00" position="2.23,8.64" value="18.80" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.00" end="69.70" ego="car_SW.1" foe="walk_EW.7" equipped="0">
        <minTTC time="45.40" position="5.85,9.28" value="2.34" speed="10.39" />
        <maxDRAC time="45.50" position="5.71,9.28" value="1.94" speed="9.49" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="48.00" position="2.23,9.28" value="19.44" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.10" end="82.20" ego="car_EN.1" foe="walk_ES.9" equipped="0">
        <minTTC time="78.40" position="8.16,6.40" value="0.00" speed="4.87" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="78.40" position="8.16,6.40" value="0.00" />
        <minDistance time="78.80" position="8.16,6.40" value="-0.22" />
        <contact time="78.40" speed="4.86" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.10" end="80.40" ego="car_EW.0" foe="walk_ES.9" equipped="1">
        <minTTC time="64.60" position="8.16,6.52" value="0.53" speed="0.38" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="76.50" position="8.16,6.40" value="0.61" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.10" end="52.10" ego="car_WN.0" foe="walk_EN.7" equipped="0">
        <minTTC time="48.10" position="12.83,7.36" value="1.92" speed="6.77" />
        <maxDRAC time="48.10" position="12.83,7.36" value="1.77" speed="6.77" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="49.83" position="10.42,7.26" value="8.21" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.40" end="68.90" ego="car_SE.1" foe="walk_SW.2" equipped="1">
        <minTTC time="45.90" position="6.40,-8.14" value="1.63" speed="12.81" />
        <maxDRAC time="45.50" position="6.95,-8.53" value="4.19" speed="15.28" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="47.90" position="3.62,-8.00" value="9.71" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.50" end="120.00" ego="car_SE.1" foe="walk_SW.6" equipped="1">
        <minTTC time="46.30" position="6.34,-7.36" value="1.77" speed="10.10" />
        <maxDRAC time="46.30" position="6.34,-7.36" value="2.85" speed="10.10" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="48.00" position="3.98,-7.36" value="10.33" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.50" end="120.00" ego="car_SE.1" foe="walk_SW.7" equipped="1">
        <minTTC time="45.70" position="6.30,-7.36" value="1.79" speed="14.08" />
        <maxDRAC time="45.70" position="6.30,-7.36" value="3.94" speed="14.08" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="47.90" position="3.25,-7.36" value="10.37" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.50" end="52.00" ego="car_WN.0" foe="walk_EW.2" equipped="0">
        <minTTC time="48.10" position="13.68,8.00" value="2.05" speed="6.77" />
        <maxDRAC time="48.10" position="13.68,8.00" value="1.65" speed="6.77" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="49.91" position="11.16,7.53" value="8.95" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="46.20" end="52.00" ego="car_WN.0" foe="walk_EN.2" equipped="0">
        <minTTC time="48.00" position="16.23,8.00" value="2.50" speed="6.51" />
        <maxDRAC time="48.00" position="16.23,8.00" value="1.30" speed="6.51" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="49.99" position="13.45,8.00" value="11.17" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="46.30" end="61.00" ego="car_ES.0" foe="walk_WS.1" equipped="0">
        <minTTC time="53.60" position="-8.46,-7.71" value="2.53" speed="3.26" />
        <maxDRAC time="48.00" position="-16.28,-8.00" value="0.57" speed="4.16" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="57.44" position="-7.36,-12.78" value="4.77" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="46.40" end="81.50" ego="car_WE.1" foe="walk_SW.3" equipped="1">
        <minTTC time="57.20" position="-10.31,-5.72" value="1.73" speed="0.00" />
        <maxDRAC time="57.20" position="-10.31,-5.72" value="0.00" speed="0.00" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="60.00" position="-13.00,-6.72" value="0.93" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="47.70" end="83.40" ego="car_WE.1" foe="walk_SW.1" equipped="1">
        <minTTC time="59.30" position="-9.13,-7.07" value="2.91" speed="0.00" />
        <maxDRAC time="50.20" position="3.10,-7.88" value="0.37" speed="3.12" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="62.00" position="-13.06,-7.36" value="1.57" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="48.00" end="77.10" ego="car_WN.1" foe="walk_EW.2" equipped="0">
        <minTTC time="50.00" position="11.04,7.48" value="2.56" speed="4.57" />
        <maxDRAC time="50.00" position="11.04,7.48" value="0.89" speed="4.57" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="57.95" position="0.23,8.64" value="2.64" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="48.30" end="62.80" ego="car_ES.1" foe="walk_WS.1" equipped="1">
        <minTTC time="58.40" position="-7.36,-14.11" value="2.51" speed="5.18" />
        <maxDRAC time="58.40" position="-7.36,-14.11" value="1.03" speed="5.18" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="59.90" position="-7.36,-16.20" value="4.77" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="48.90" end="120.00" ego="car_WS.0" foe="walk_SW.8" equipped="1">
        <minTTC time="77.00" position="-6.99,-6.78" value="0.00" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="77.00" position="-6.99,-6.78" value="0.00" />
        <minDistance time="77.20" position="-6.88,-6.51" value="-0.27" />
        <contact time="76.93" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="49.20" end="62.40" ego="car_ES.1" foe="walk_WS.8" equipped="1">
        <minTTC time="58.10" position="-7.77,-9.31" value="1.88" speed="4.61" />
        <maxDRAC time="58.00" position="-7.87,-9.21" value="1.14" speed="4.44" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="59.00" position="-7.64,-10.31" value="5.25" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="50.10" end="61.10" ego="car_ES.0" foe="walk_WS.10" equipped="0">
        <minTTC time="53.60" position="-7.86,-9.21" value="2.74" speed="3.26" />
        <maxDRAC time="53.60" position="-7.86,-9.21" value="0.60" speed="3.26" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="57.80" position="-8.00,-14.76" value="5.41" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="50.10" end="62.90" ego="car_ES.1" foe="walk_WS.10" equipped="1">
        <minTTC time="58.40" position="-8.00,-15.59" value="2.92" speed="5.18" />
        <maxDRAC time="58.40" position="-8.00,-15.59" value="0.89" speed="5.18" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="60.10" position="-8.00,-17.96" value="5.41" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="50.10" end="80.40" ego="car_EW.0" foe="walk_ES.10" equipped="1">
        <minTTC time="66.80" position="8.80,6.51" value="0.52" speed="0.21" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="76.20" position="8.80,6.40" value="0.61" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="50.60" end="78.90" ego="car_WN.1" foe="walk_NE.4" equipped="0">
        <minTTC time="NA" position="NA" value="NA" speed="NA" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="75.20" position="2.18,8.00" value="1.90" />
        <minDistance time="71.90" position="0.24,8.00" value="1.93" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="55.10" end="120.00" ego="car_WS.0" foe="walk_WN.11" equipped="1">
        <minTTC time="65.10" position="-8.80,-6.49" value="0.12" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="65.20" position="-8.80,-6.40" value="0.08" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="56.00" end="120.00" ego="car_SE.1" foe="walk_ES.9" equipped="1">
        <minTTC time="103.00" position="6.16,-8.50" value="0.00" speed="0.00" />
        <maxDRAC time="95.30" position="7.65,0.23" value="0.12" speed="0.93" />
        <PET time="103.00" position="6.16,-8.50" value="0.00" />
        <minDistance time="103.30" position="5.73,-9.58" value="-0.32" />
        <contact time="102.98" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="56.50" end="97.10" ego="car_WS.0" foe="walk_WS.6" equipped="1">
        <minTTC time="74.20" position="-11.87,-7.39" value="2.20" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="76.00" position="-9.36,-7.00" value="0.81" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="56.90" end="120.00" ego="car_WS.0" foe="walk_WN.2" equipped="1">
        <minTTC time="77.10" position="-8.59,-6.60" value="0.27" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="77.10" position="-8.59,-6.60" value="0.21" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="58.20" end="120.00" ego="car_SE.1" foe="walk_ES.10" equipped="1">
        <minTTC time="108.00" position="6.13,-8.41" value="0.00" speed="0.00" />
        <maxDRAC time="99.60" position="8.27,0.19" value="0.00" speed="0.00" />
        <PET time="108.00" position="6.13,-8.41" value="0.00" />
        <minDistance time="108.20" position="5.73,-9.38" value="-0.35" />
        <contact time="107.94" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="65.90" end="102.00" ego="car_EW.1" foe="walk_NE.4" equipped="0">
        <minTTC time="79.10" position="9.28,7.26" value="1.40" speed="3.95" />
        <maxDRAC time="78.30" position="8.76,7.27" value="0.53" speed="2.47" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="83.40" position="15.33,7.36" value="1.57" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="68.10" end="120.00" ego="car_NE.1" foe="walk_SW.5" equipped="1">
        <minTTC time="93.00" position="6.40,-8.80" value="2.09" speed="5.80" />
        <maxDRAC time="92.90" position="6.40,-8.80" value="1.40" speed="5.97" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="112.70" position="6.40,-8.80" value="7.15" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="68.80" end="120.00" ego="car_WS.0" foe="walk_WE.3" equipped="1">
        <minTTC time="88.40" position="-9.95,-7.66" value="1.87" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.80" position="-9.40,-7.64" value="1.43" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="69.40" end="110.50" ego="car_WS.0" foe="walk_WS.3" equipped="1">
        <minTTC time="89.40" position="-9.42,-7.57" value="1.60" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="89.50" position="-9.38,-7.53" value="1.32" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="70.10" end="120.00" ego="car_WS.0" foe="walk_WE.7" equipped="1">
        <minTTC time="89.10" position="-10.69,-7.78" value="2.25" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="93.10" position="-6.40,-8.00" value="1.20" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="70.10" end="120.00" ego="car_WS.0" foe="walk_WN.14" equipped="1">
        <minTTC time="88.60" position="-8.84,-7.15" value="0.71" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="89.40" position="-8.88,-6.69" value="0.37" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="71.10" end="120.00" ego="car_SE.1" foe="walk_ES.1" equipped="1">
        <minTTC time="101.00" position="6.41,-7.63" value="0.13" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="101.00" position="6.41,-7.63" value="0.18" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="75.20" end="120.00" ego="car_WS.0" foe="walk_WN.4" equipped="1">
        <minTTC time="94.80" position="-9.18,-7.43" value="1.02" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="95.80" position="-9.32,-6.82" value="0.63" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="75.50" end="120.00" ego="car_SE.1" foe="walk_SN.8" equipped="1">
        <minTTC time="101.30" position="7.41,-11.87" value="2.43" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="102.40" position="7.02,-10.34" value="1.05" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="75.80" end="82.70" ego="car_EN.1" foe="walk_NE.6" equipped="0">
        <minTTC time="78.90" position="-8.00,21.27" value="2.67" speed="6.17" />
        <maxDRAC time="78.90" position="-8.00,21.27" value="1.16" speed="6.17" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="80.60" position="-8.00,18.91" value="11.81" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="76.20" end="82.80" ego="car_EN.1" foe="walk_NE.7" equipped="0">
        <minTTC time="78.90" position="-8.00,22.13" value="2.75" speed="6.17" />
        <maxDRAC time="78.90" position="-8.00,22.13" value="1.12" speed="6.17" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="80.70" position="-8.00,19.63" value="11.81" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="76.50" end="82.90" ego="car_EN.1" foe="walk_NS.0" equipped="0">
        <minTTC time="78.90" position="-7.36,23.38" value="2.86" speed="6.17" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="80.80" position="-7.36,20.74" value="11.17" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="76.50" end="82.90" ego="car_EN.1" foe="walk_NW.9" equipped="0">
        <minTTC time="78.90" position="-8.00,22.98" value="2.82" speed="6.17" />
        <maxDRAC time="78.90" position="-8.00,22.98" value="1.09" speed="6.17" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="80.80" position="-8.00,20.34" value="11.81" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="76.50" end="120.00" ego="car_SE.1" foe="walk_SW.4" equipped="1">
        <minTTC time="103.70" position="7.00,-9.87" value="1.46" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="104.80" position="6.58,-8.53" value="0.39" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="76.50" end="97.00" ego="car_SN.1" foe="walk_EW.13" equipped="1">
        <minTTC time="93.50" position="6.42,9.80" value="1.14" speed="7.30" />
        <maxDRAC time="93.50" position="6.42,9.80" value="3.19" speed="7.30" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="94.50" position="6.40,9.92" value="0.61" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="76.70" end="83.00" ego="car_EN.1" foe="walk_NW.0" equipped="0">
        <minTTC time="79.00" position="-7.36,24.10" value="2.74" speed="6.27" />
        <maxDRAC time="79.00" position="-7.36,24.10" value="1.14" speed="6.27" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="80.90" position="-7.36,21.46" value="11.17" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="76.80" end="82.90" ego="car_EN.1" foe="walk_NE.1" equipped="0">
        <minTTC time="78.90" position="-8.00,23.85" value="2.90" speed="6.17" />
        <maxDRAC time="78.90" position="-8.00,23.85" value="1.06" speed="6.17" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="80.80" position="-8.00,21.21" value="11.81" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="77.00" end="120.00" ego="car_WS.0" foe="walk_WE.4" equipped="1">
        <minTTC time="96.50" position="-9.78,-7.67" value="1.83" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="96.80" position="-9.47,-7.62" value="1.43" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="77.60" end="120.00" ego="car_WS.0" foe="walk_WN.10" equipped="1">
        <minTTC time="97.30" position="-9.45,-7.58" value="1.22" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="97.80" position="-8.79,-7.38" value="1.01" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="79.50" end="120.00" ego="car_WS.0" foe="walk_WN.8" equipped="1">
        <minTTC time="101.00" position="-8.74,-7.95" value="1.36" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="101.50" position="-7.52,-6.90" value="0.20" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="80.50" end="120.00" ego="car_WS.0" foe="walk_WN.12" equipped="1">
        <minTTC time="100.80" position="-8.36,-7.20" value="0.93" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="101.10" position="-8.02,-6.90" value="0.34" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="80.70" end="120.00" ego="car_SE.1" foe="walk_SW.11" equipped="1">
        <minTTC time="106.70" position="7.77,-11.58" value="2.91" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="108.30" position="7.62,-9.47" value="1.54" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="81.30" end="120.00" ego="car_SW.1" foe="walk_NE.6" equipped="0">
        <minTTC time="92.80" position="-6.40,8.16" value="2.81" speed="4.22" />
        <maxDRAC time="92.80" position="-6.40,8.16" value="0.75" speed="4.22" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="-6.40,8.16" value="6.35" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="81.90" end="120.00" ego="car_SW.1" foe="walk_NE.7" equipped="0">
        <minTTC time="92.70" position="-6.40,8.80" value="2.75" speed="4.67" />
        <maxDRAC time="92.70" position="-6.40,8.80" value="0.85" speed="4.67" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="-6.40,8.80" value="6.99" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="83.00" end="120.00" ego="car_WS.0" foe="walk_WN.15" equipped="1">
        <minTTC time="102.60" position="-9.30,-7.49" value="1.64" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="102.70" position="-9.17,-7.44" value="1.18" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="83.10" end="120.00" ego="car_SW.1" foe="walk_NE.1" equipped="0">
        <minTTC time="92.80" position="-6.40,7.52" value="2.68" speed="4.22" />
        <maxDRAC time="92.80" position="-6.40,7.52" value="0.79" speed="4.22" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="-6.40,7.52" value="5.72" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.00" end="89.30" ego="car_ES.2" foe="walk_SW.8" equipped="1">
        <minTTC time="86.00" position="-6.72,-6.40" value="0.99" speed="8.90" />
        <maxDRAC time="86.00" position="-6.72,-6.40" value="4.49" speed="8.90" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="86.67" position="-6.72,-6.40" value="4.64" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.10" end="89.30" ego="car_ES.2" foe="walk_SW.6" equipped="1">
        <minTTC time="85.90" position="-7.36,-6.40" value="1.15" speed="8.89" />
        <maxDRAC time="85.90" position="-7.36,-6.40" value="3.86" speed="8.89" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="87.13" position="-7.36,-6.40" value="5.27" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.10" end="89.30" ego="car_ES.2" foe="walk_SW.7" equipped="1">
        <minTTC time="85.90" position="-8.00,-6.40" value="1.21" speed="8.89" />
        <maxDRAC time="85.90" position="-8.00,-6.40" value="3.66" speed="8.89" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="86.73" position="-8.00,-6.40" value="5.90" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.10" end="89.20" ego="car_ES.2" foe="walk_WN.11" equipped="1">
        <minTTC time="85.90" position="-8.80,-6.40" value="1.29" speed="8.89" />
        <maxDRAC time="85.90" position="-8.80,-6.40" value="3.45" speed="8.89" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="86.74" position="-8.80,-6.40" value="6.69" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.10" end="90.00" ego="car_ES.2" foe="walk_WS.2" equipped="1">
        <minTTC time="86.30" position="-8.00,-11.85" value="1.36" speed="8.90" />
        <maxDRAC time="86.30" position="-8.00,-11.85" value="3.27" speed="8.90" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="87.35" position="-8.00,-13.31" value="5.40" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.20" end="89.30" ego="car_ES.2" foe="walk_WN.2" equipped="1">
        <minTTC time="85.90" position="-8.80,-6.87" value="1.32" speed="8.89" />
        <maxDRAC time="85.90" position="-8.80,-6.87" value="3.38" speed="8.89" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="86.76" position="-8.80,-6.87" value="6.62" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.30" end="90.30" ego="car_ES.2" foe="walk_WS.0" equipped="1">
        <minTTC time="86.50" position="-8.00,-16.16" value="1.60" speed="8.89" />
        <maxDRAC time="86.50" position="-8.00,-16.16" value="2.77" speed="8.89" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="87.90" position="-8.00,-18.11" value="5.41" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.30" end="90.20" ego="car_WN.2" foe="walk_EW.5" equipped="1">
        <minTTC time="86.60" position="6.40,8.64" value="1.12" speed="7.99" />
        <maxDRAC time="86.60" position="6.40,8.64" value="3.56" speed="7.99" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="87.48" position="6.40,8.64" value="4.01" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.40" end="90.00" ego="car_WN.2" foe="walk_ES.1" equipped="1">
        <minTTC time="86.40" position="7.52,6.40" value="1.26" speed="7.98" />
        <maxDRAC time="86.40" position="7.52,6.40" value="3.16" speed="7.98" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="87.25" position="7.52,6.40" value="5.43" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.40" end="90.00" ego="car_WN.2" foe="walk_ES.10" equipped="1">
        <minTTC time="86.40" position="8.80,6.40" value="1.40" speed="7.98" />
        <maxDRAC time="86.40" position="8.80,6.40" value="2.85" speed="7.98" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="87.26" position="8.80,6.40" value="6.69" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.40" end="90.00" ego="car_WN.2" foe="walk_ES.9" equipped="1">
        <minTTC time="86.40" position="8.16,6.40" value="1.33" speed="7.98" />
        <maxDRAC time="86.40" position="8.16,6.40" value="3.00" speed="7.98" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="87.26" position="8.16,6.40" value="6.06" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.40" end="90.30" ego="car_WN.2" foe="walk_EW.15" equipped="1">
        <minTTC time="86.70" position="6.40,9.19" value="1.07" speed="7.98" />
        <maxDRAC time="86.70" position="6.40,9.19" value="3.74" speed="7.98" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.04" position="6.40,9.28" value="3.92" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.40" end="90.20" ego="car_WN.2" foe="walk_EW.16" equipped="1">
        <minTTC time="86.60" position="6.40,8.00" value="1.07" speed="7.99" />
        <maxDRAC time="86.60" position="6.40,8.00" value="3.74" speed="7.99" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="87.43" position="6.40,8.00" value="4.10" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.50" end="90.70" ego="car_ES.2" foe="walk_WS.6" equipped="1">
        <minTTC time="86.70" position="-7.36,-21.44" value="1.97" speed="8.89" />
        <maxDRAC time="86.70" position="-7.36,-21.44" value="2.25" speed="8.89" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.40" position="-7.36,-23.81" value="4.77" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.60" end="89.40" ego="car_ES.2" foe="walk_WE.3" equipped="1">
        <minTTC time="85.90" position="-13.43,-8.00" value="1.61" speed="8.89" />
        <maxDRAC time="85.90" position="-13.43,-8.00" value="2.76" speed="8.89" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="87.43" position="-11.30,-7.99" value="9.00" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.60" end="89.30" ego="car_ES.2" foe="walk_WN.14" equipped="1">
        <minTTC time="85.90" position="-12.57,-8.00" value="1.54" speed="8.89" />
        <maxDRAC time="85.90" position="-12.57,-8.00" value="2.89" speed="8.89" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="87.40" position="-10.48,-8.00" value="8.17" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.70" end="89.30" ego="car_ES.2" foe="walk_WS.3" equipped="1">
        <minTTC time="85.80" position="-14.42,-8.00" value="1.79" speed="8.89" />
        <maxDRAC time="85.80" position="-14.42,-8.00" value="2.49" speed="8.89" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="87.45" position="-12.13,-8.00" value="9.83" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.80" end="89.30" ego="car_ES.2" foe="walk_WE.7" equipped="1">
        <minTTC time="85.80" position="-15.28,-8.00" value="1.86" speed="8.89" />
        <maxDRAC time="85.80" position="-15.28,-8.00" value="2.38" speed="8.89" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="87.46" position="-12.97,-8.00" value="10.67" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.90" end="90.90" ego="car_ES.2" foe="walk_WS.4" equipped="1">
        <minTTC time="86.70" position="-8.00,-24.44" value="2.38" speed="8.89" />
        <maxDRAC time="86.70" position="-8.00,-24.44" value="1.87" speed="8.89" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.70" position="-8.00,-27.22" value="5.41" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.00" end="90.10" ego="car_WN.2" foe="walk_EW.13" equipped="1">
        <minTTC time="86.40" position="13.90,8.00" value="1.78" speed="7.98" />
        <maxDRAC time="86.40" position="13.90,8.00" value="2.24" speed="7.98" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.10" position="11.54,8.00" value="9.26" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.10" end="120.00" ego="car_SE.1" foe="walk_SN.17" equipped="1">
        <minTTC time="96.40" position="7.36,-11.56" value="2.44" speed="1.20" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="97.90" position="7.00,-9.47" value="0.95" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.10" end="120.00" ego="car_WS.0" foe="walk_WN.17" equipped="1">
        <minTTC time="96.90" position="-8.33,-7.19" value="0.92" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="99.40" position="-6.88,-6.90" value="0.03" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.40" end="89.10" ego="car_ES.2" foe="walk_WN.4" equipped="1">
        <minTTC time="85.70" position="-21.87,-8.00" value="2.55" speed="8.90" />
        <maxDRAC time="85.70" position="-21.87,-8.00" value="1.75" speed="8.90" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="87.50" position="-19.37,-8.00" value="17.00" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.60" end="89.00" ego="car_ES.2" foe="walk_WN.17" equipped="1">
        <minTTC time="85.70" position="-23.91,-8.00" value="2.86" speed="8.90" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="87.50" position="-21.41,-8.00" value="19.01" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.80" end="89.90" ego="car_WN.2" foe="walk_EN.9" equipped="1">
        <minTTC time="86.10" position="21.76,8.00" value="2.82" speed="7.99" />
        <maxDRAC time="86.10" position="21.76,8.00" value="1.42" speed="7.99" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.12" position="18.94,8.00" value="16.56" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="88.10" end="120.00" ego="car_NE.1" foe="walk_ES.15" equipped="1">
        <minTTC time="112.30" position="8.00,-1.94" value="1.09" speed="3.62" />
        <maxDRAC time="112.30" position="8.00,-1.94" value="1.66" speed="3.62" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="112.60" position="8.00,-2.36" value="2.78" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="90.40" end="120.00" ego="car_NE.1" foe="walk_SW.14" equipped="1">
        <minTTC time="93.00" position="8.00,-13.51" value="2.42" speed="5.80" />
        <maxDRAC time="93.00" position="8.00,-13.51" value="1.20" speed="5.80" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="104.30" position="8.62,1.95" value="5.83" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="90.80" end="120.00" ego="car_SN.2" foe="walk_ES.10" equipped="1">
        <minTTC time="108.50" position="5.72,-9.79" value="2.99" speed="0.00" />
        <maxDRAC time="103.90" position="7.98,-5.79" value="0.00" speed="0.00" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="111.90" position="6.72,-14.32" value="0.93" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="91.20" end="120.00" ego="car_NE.1" foe="walk_ES.11" equipped="1">
        <minTTC time="112.30" position="8.00,-0.56" value="0.84" speed="3.62" />
        <maxDRAC time="112.30" position="8.00,-0.56" value="2.14" speed="3.62" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="112.60" position="8.00,-0.98" value="2.14" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="91.30" end="120.00" ego="car_NE.1" foe="walk_SN.17" equipped="1">
        <minTTC time="93.00" position="8.00,-16.28" value="2.77" speed="5.80" />
        <maxDRAC time="92.90" position="8.00,-16.42" value="1.06" speed="5.97" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="105.97" position="8.64,1.50" value="5.84" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="91.60" end="120.00" ego="car_NE.1" foe="walk_ES.8" equipped="1">
        <minTTC time="112.40" position="8.00,0.18" value="1.14" speed="2.61" />
        <maxDRAC time="112.50" position="8.00,0.04" value="0.43" speed="1.59" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="112.70" position="8.00,-0.24" value="2.00" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="92.20" end="120.00" ego="car_SE.1" foe="walk_ES.15" equipped="1">
        <minTTC time="117.10" position="6.60,-7.44" value="0.33" speed="0.00" />
        <maxDRAC time="116.10" position="7.58,-6.46" value="0.00" speed="0.00" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="118.00" position="6.13,-7.28" value="0.31" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="92.60" end="120.00" ego="car_SW.2" foe="walk_ES.15" equipped="1">
        <minTTC time="118.00" position="6.13,-7.28" value="2.95" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="118.00" position="6.13,-7.28" value="3.95" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="92.90" end="120.00" ego="car_WS.0" foe="walk_WE.6" equipped="1">
        <minTTC time="111.60" position="-10.54,-7.83" value="2.26" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="111.70" position="-10.40,-7.43" value="1.52" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="93.10" end="120.00" ego="car_SE.1" foe="walk_ES.11" equipped="1">
        <minTTC time="118.20" position="7.43,-8.43" value="2.55" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="118.70" position="7.15,-8.42" value="0.95" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="93.20" end="120.00" ego="car_SE.1" foe="walk_ES.8" equipped="1">
        <minTTC time="119.40" position="6.49,-8.00" value="0.17" speed="0.00" />
        <maxDRAC time="117.70" position="7.94,-6.76" value="0.00" speed="0.00" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="119.50" position="6.40,-8.00" value="0.15" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="94.70" end="120.00" ego="car_NE.1" foe="walk_SW.11" equipped="1">
        <minTTC time="112.30" position="8.64,-4.04" value="1.11" speed="3.62" />
        <maxDRAC time="112.30" position="8.64,-4.04" value="1.64" speed="3.62" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="115.04" position="8.64,-0.23" value="2.64" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="95.10" end="120.00" ego="car_NE.1" foe="walk_ES.19" equipped="1">
        <minTTC time="112.50" position="8.00,1.52" value="2.04" speed="1.59" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="113.76" position="8.00,-0.23" value="2.00" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="95.10" end="120.00" ego="car_SE.1" foe="walk_ES.19" equipped="1">
        <minTTC time="120.00" position="6.84,-8.10" value="0.71" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="6.84,-8.10" value="0.61" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="95.10" end="120.00" ego="car_WS.0" foe="walk_WN.19" equipped="1">
        <minTTC time="112.10" position="-9.24,-7.47" value="1.60" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="113.20" position="-9.35,-6.83" value="0.65" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="97.00" end="120.00" ego="car_WS.0" foe="walk_WS.16" equipped="1">
        <minTTC time="114.70" position="-11.97,-7.99" value="2.91" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="115.90" position="-10.31,-7.67" value="1.72" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="97.60" end="120.00" ego="car_NE.1" foe="walk_SE.15" equipped="1">
        <minTTC time="112.20" position="8.53,-8.55" value="2.56" speed="3.51" />
        <maxDRAC time="112.10" position="8.43,-8.65" value="0.64" speed="3.32" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="113.20" position="9.34,-7.64" value="7.24" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="98.30" end="120.00" ego="car_NE.1" foe="walk_SE.9" equipped="1">
        <minTTC time="112.00" position="7.70,-9.38" value="2.86" speed="3.12" />
        <maxDRAC time="112.00" position="7.70,-9.38" value="0.55" speed="3.12" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="113.90" position="9.42,-7.64" value="7.29" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="99.60" end="120.00" ego="car_WS.0" foe="walk_WN.16" equipped="1">
        <minTTC time="119.30" position="-9.20,-7.45" value="1.56" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="119.40" position="-9.17,-7.44" value="1.18" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="100.10" end="120.00" ego="car_SE.1" foe="walk_ES.20" equipped="1">
        <minTTC time="116.90" position="6.38,-7.65" value="0.11" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="116.90" position="6.38,-7.65" value="0.15" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="100.10" end="120.00" ego="car_WS.0" foe="walk_WS.20" equipped="1">
        <minTTC time="112.10" position="-11.72,-7.78" value="2.59" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="113.10" position="-10.33,-7.66" value="1.72" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="100.20" end="120.00" ego="car_SE.1" foe="walk_SN.11" equipped="1">
        <minTTC time="118.60" position="7.78,-11.95" value="2.99" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="7.64,-10.00" value="1.63" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="105.10" end="120.00" ego="car_WS.0" foe="walk_WE.21" equipped="1">
        <minTTC time="117.50" position="-9.79,-7.64" value="1.80" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="117.50" position="-9.79,-7.64" value="1.55" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="110.10" end="120.00" ego="car_SE.1" foe="walk_SW.22" equipped="1">
        <minTTC time="119.30" position="6.76,-9.02" value="0.64" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="119.50" position="6.69,-8.88" value="0.54" />
        <brakeActivations value="0" times="" />
    </conflict>
</SSMLog>
