<?xml version="1.0" encoding="UTF-8"?>
<SSMLog>
    <conflict begin="4.80" end="11.70" ego="car_NE.0" foe="walk_SW.0" equipped="1">
        <minTTC time="5.80" position="8.00,-15.84" value="2.58" speed="6.30" />
        <maxDRAC time="5.80" position="8.00,-15.84" value="1.22" speed="6.30" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="9.60" position="8.00,-10.56" value="8.31" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="5.30" end="11.20" ego="car_SW.0" foe="walk_NE.1" equipped="0">
        <minTTC time="7.50" position="-8.55,7.67" value="1.05" speed="8.06" />
        <maxDRAC time="7.50" position="-8.55,7.67" value="3.84" speed="8.06" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="8.94" position="-8.64,6.14" value="3.80" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="6.10" end="11.00" ego="car_SW.0" foe="walk_NW.0" equipped="0">
        <minTTC time="7.00" position="-8.00,17.94" value="2.57" speed="7.13" />
        <maxDRAC time="7.00" position="-8.00,17.94" value="1.39" speed="7.13" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="9.00" position="-8.00,15.16" value="12.79" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="10.10" end="47.80" ego="car_NW.0" foe="walk_NS.2" equipped="1">
        <minTTC time="21.70" position="-7.93,11.17" value="2.54" speed="1.12" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="25.46" position="-8.64,6.19" value="0.92" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="10.10" end="43.00" ego="car_NW.0" foe="walk_NW.2" equipped="1">
        <minTTC time="19.70" position="-7.37,11.64" value="2.11" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="21.30" position="-7.00,9.42" value="0.83" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="15.10" end="76.40" ego="car_NW.0" foe="walk_EW.3" equipped="1">
        <minTTC time="53.80" position="-5.48,9.92" value="0.00" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="53.80" position="-5.48,9.92" value="0.00" />
        <minDistance time="53.84" position="-5.54,9.92" value="-0.04" />
        <contact time="53.75" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="15.10" end="120.00" ego="car_NW.0" foe="walk_NE.3" equipped="1">
        <minTTC time="23.60" position="-6.50,8.80" value="0.13" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="23.70" position="-6.40,8.80" value="0.07" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="15.10" end="54.60" ego="car_NW.0" foe="walk_NW.3" equipped="1">
        <minTTC time="32.90" position="-7.64,9.38" value="2.15" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="32.90" position="-7.64,9.38" value="1.44" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="19.30" end="120.00" ego="car_NW.0" foe="walk_NE.2" equipped="1">
        <minTTC time="41.20" position="-6.85,7.81" value="0.00" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="41.20" position="-6.85,7.81" value="0.00" />
        <minDistance time="41.80" position="-6.40,7.52" value="-0.54" />
        <contact time="41.19" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="22.60" end="120.00" ego="car_WS.0" foe="walk_SN.2" equipped="1">
        <minTTC time="49.90" position="8.00,-6.40" value="2.73" speed="5.85" />
        <maxDRAC time="49.90" position="8.00,-6.40" value="1.07" speed="5.85" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="79.70" position="8.00,-6.40" value="14.25" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="25.10" end="64.50" ego="car_NW.0" foe="walk_NW.5" equipped="1">
        <minTTC time="42.80" position="-7.64,9.46" value="2.21" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="42.90" position="-7.58,9.50" value="1.44" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="29.70" end="76.70" ego="car_EN.0" foe="walk_EW.1" equipped="1">
        <minTTC time="51.80" position="10.49,7.39" value="1.75" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="52.60" position="9.38,7.00" value="0.82" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="33.00" end="76.90" ego="car_EN.0" foe="walk_EN.6" equipped="1">
        <minTTC time="55.70" position="9.57,7.00" value="1.01" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="55.80" position="9.43,7.00" value="0.83" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="35.10" end="120.00" ego="car_EN.0" foe="walk_ES.7" equipped="1">
        <minTTC time="47.00" position="3.97,8.00" value="2.19" speed="3.32" />
        <maxDRAC time="47.10" position="3.83,8.00" value="0.34" speed="2.30" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="43.40" position="10.34,7.00" value="1.56" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="35.10" end="120.00" ego="car_NW.0" foe="walk_ES.7" equipped="1">
        <minTTC time="54.40" position="-4.08,8.82" value="0.00" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="54.40" position="-4.08,8.82" value="0.00" />
        <minDistance time="54.68" position="-4.08,9.00" value="-0.10" />
        <contact time="54.31" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="35.10" end="120.00" ego="car_NW.0" foe="walk_NE.7" equipped="1">
        <minTTC time="36.90" position="-6.53,8.16" value="0.00" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="36.90" position="-6.53,8.16" value="0.00" />
        <minDistance time="37.00" position="-6.40,8.16" value="-0.23" />
        <contact time="36.80" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="35.10" end="120.00" ego="car_NW.0" foe="walk_NS.7" equipped="1">
        <minTTC time="44.30" position="-7.00,9.50" value="1.40" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="46.80" position="-8.00,6.40" value="0.33" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="35.10" end="120.00" ego="car_WS.0" foe="walk_WN.7" equipped="1">
        <minTTC time="60.50" position="-10.88,-6.74" value="1.16" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="60.90" position="-10.32,-6.39" value="0.50" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="35.50" end="55.50" ego="car_WE.0" foe="walk_SW.5" equipped="1">
        <minTTC time="48.40" position="7.55,-9.60" value="2.75" speed="4.97" />
        <maxDRAC time="48.10" position="7.48,-10.03" value="0.66" speed="4.40" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="50.10" position="5.91,-8.00" value="2.21" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="36.60" end="85.40" ego="car_WS.0" foe="walk_WS.7" equipped="1">
        <minTTC time="62.60" position="-11.77,-7.74" value="2.56" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="64.40" position="-9.46,-7.62" value="1.43" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="38.80" end="90.20" ego="car_WS.0" foe="walk_WE.1" equipped="1">
        <minTTC time="64.70" position="-11.71,-7.38" value="2.14" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="66.40" position="-9.16,-7.06" value="0.81" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="40.10" end="66.80" ego="car_ES.0" foe="walk_SW.2" equipped="1">
        <minTTC time="58.90" position="0.58,-8.00" value="1.43" speed="2.69" />
        <maxDRAC time="59.00" position="0.44,-8.00" value="0.55" speed="1.67" />
        <PET time="63.30" position="-2.20,-8.00" value="2.40" />
        <minDistance time="59.49" position="-0.23,-8.00" value="2.00" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="40.10" end="56.50" ego="car_WE.0" foe="walk_SN.8" equipped="1">
        <minTTC time="50.30" position="8.64,-6.46" value="0.48" speed="3.10" />
        <maxDRAC time="48.50" position="7.91,-8.90" value="1.02" speed="5.16" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="52.00" position="8.64,-6.40" value="0.61" />
        <brakeActivations value="1" times="49.82" />
    </conflict>
    <conflict begin="40.10" end="81.20" ego="car_WS.0" foe="walk_WS.8" equipped="1">
        <minTTC time="58.10" position="-12.18,-7.41" value="2.32" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="60.10" position="-9.40,-7.00" value="0.82" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="40.30" end="98.90" ego="car_NW.0" foe="walk_NE.0" equipped="1">
        <minTTC time="60.70" position="-6.87,7.80" value="0.00" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="60.70" position="-6.87,7.80" value="0.00" />
        <minDistance time="72.40" position="-6.26,6.83" value="-0.98" />
        <contact time="60.69" speed="0.00" sumoTime="62.00" sumoSpeed="0.00" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="40.60" end="120.00" ego="car_EN.0" foe="walk_ES.3" equipped="1">
        <minTTC time="62.70" position="10.45,7.76" value="2.15" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="63.50" position="9.45,7.63" value="1.44" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="41.10" end="81.00" ego="car_WS.0" foe="walk_SW.5" equipped="1">
        <minTTC time="60.80" position="-8.16,-6.50" value="0.00" speed="0.00" />
        <maxDRAC time="50.10" position="5.91,-8.00" value="0.75" speed="3.81" />
        <PET time="60.80" position="-8.16,-6.50" value="0.00" />
        <minDistance time="60.90" position="-8.28,-6.45" value="-0.03" />
        <contact time="60.79" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="41.60" end="85.60" ego="car_NW.0" foe="walk_EW.4" equipped="1">
        <minTTC time="62.30" position="-5.48,9.92" value="0.00" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="62.30" position="-5.48,9.92" value="0.00" />
        <minDistance time="62.35" position="-5.54,9.92" value="-0.04" />
        <contact time="62.25" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="41.70" end="90.70" ego="car_WS.0" foe="walk_WS.1" equipped="1">
        <minTTC time="69.40" position="-9.68,-7.01" value="1.05" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="69.60" position="-9.40,-7.00" value="0.82" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="42.70" end="120.00" ego="car_NW.0" foe="walk_NS.1" equipped="1">
        <minTTC time="61.60" position="-7.00,9.43" value="1.35" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="63.60" position="-8.00,6.90" value="0.56" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="42.80" end="86.40" ego="car_NW.0" foe="walk_EW.1" equipped="1">
        <minTTC time="63.80" position="-5.52,9.92" value="0.00" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="63.80" position="-5.52,9.92" value="0.00" />
        <minDistance time="63.82" position="-5.54,9.92" value="-0.04" />
        <contact time="63.72" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="43.90" end="71.80" ego="car_NE.1" foe="walk_WN.0" equipped="1">
        <minTTC time="67.10" position="9.92,-6.40" value="3.00" speed="2.89" />
        <maxDRAC time="67.10" position="9.92,-6.40" value="0.48" speed="2.89" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="69.28" position="9.92,-6.40" value="3.85" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="43.90" end="49.90" ego="car_SW.1" foe="walk_NE.2" equipped="1">
        <minTTC time="45.60" position="-6.40,7.52" value="1.77" speed="6.41" />
        <maxDRAC time="45.60" position="-6.40,7.52" value="1.82" speed="6.41" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="47.05" position="-6.40,7.52" value="5.43" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.00" end="67.50" ego="car_NE.1" foe="walk_SW.0" equipped="1">
        <minTTC time="45.50" position="6.14,-8.00" value="1.48" speed="8.12" />
        <maxDRAC time="45.50" position="6.14,-8.00" value="2.74" speed="8.12" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="48.95" position="1.34,-8.00" value="8.40" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.00" end="67.60" ego="car_NE.1" foe="walk_SW.1" equipped="1">
        <minTTC time="45.50" position="6.14,-8.64" value="1.56" speed="8.12" />
        <maxDRAC time="45.50" position="6.14,-8.64" value="2.61" speed="8.12" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="48.95" position="1.34,-8.64" value="9.04" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.00" end="49.90" ego="car_SW.1" foe="walk_NE.3" equipped="1">
        <minTTC time="45.60" position="-6.40,8.80" value="1.95" speed="6.41" />
        <maxDRAC time="45.60" position="-6.40,8.80" value="1.65" speed="6.41" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="47.06" position="-6.40,8.80" value="6.70" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.00" end="49.90" ego="car_SW.1" foe="walk_NE.7" equipped="1">
        <minTTC time="45.60" position="-6.40,8.16" value="1.86" speed="6.41" />
        <maxDRAC time="45.60" position="-6.40,8.16" value="1.73" speed="6.41" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="47.06" position="-6.40,8.16" value="6.06" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.00" end="50.80" ego="car_SW.1" foe="walk_NW.5" equipped="1">
        <minTTC time="46.60" position="-11.76,8.00" value="2.05" speed="5.94" />
        <maxDRAC time="46.50" position="-11.62,8.00" value="1.29" speed="5.75" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="47.85" position="-13.50,8.00" value="5.41" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.10" end="50.10" ego="car_SW.1" foe="walk_NS.7" equipped="1">
        <minTTC time="46.30" position="-8.00,6.96" value="1.30" speed="5.36" />
        <maxDRAC time="46.30" position="-8.00,6.96" value="2.06" speed="5.36" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="47.24" position="-8.00,6.40" value="4.09" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.30" end="67.90" ego="car_SN.1" foe="walk_SW.0" equipped="0">
        <minTTC time="45.80" position="5.72,-8.00" value="1.33" speed="8.73" />
        <maxDRAC time="45.40" position="6.28,-8.00" value="3.58" speed="10.53" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="47.70" position="3.08,-8.00" value="3.30" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.30" end="68.20" ego="car_SN.1" foe="walk_SW.1" equipped="0">
        <minTTC time="45.90" position="5.58,-8.64" value="1.22" speed="8.28" />
        <maxDRAC time="45.40" position="6.28,-8.64" value="3.74" speed="10.53" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="47.60" position="3.22,-8.64" value="2.69" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.50" end="71.70" ego="car_NE.1" foe="walk_SN.8" equipped="1">
        <minTTC time="45.80" position="8.00,-12.47" value="2.50" speed="5.06" />
        <maxDRAC time="45.80" position="8.00,-12.47" value="1.01" speed="5.06" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="68.48" position="8.64,-6.40" value="4.01" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.50" end="68.60" ego="car_NE.1" foe="walk_SW.5" equipped="1">
        <minTTC time="45.70" position="8.00,-13.37" value="2.33" speed="6.08" />
        <maxDRAC time="45.70" position="8.00,-13.37" value="1.30" speed="6.08" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="53.39" position="1.34,-8.00" value="8.40" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.60" end="72.20" ego="car_NE.1" foe="walk_WE.8" equipped="1">
        <minTTC time="67.30" position="7.87,-8.56" value="2.57" speed="3.30" />
        <maxDRAC time="67.20" position="7.77,-8.67" value="0.59" speed="3.10" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="69.30" position="10.29,-7.64" value="5.05" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.80" end="120.00" ego="car_EN.1" foe="walk_ES.7" equipped="1">
        <minTTC time="44.80" position="8.58,6.60" value="2.49" speed="13.10" />
        <maxDRAC time="44.80" position="8.58,6.60" value="2.63" speed="13.10" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="47.10" position="3.83,8.00" value="19.85" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.90" end="120.00" ego="car_NW.0" foe="walk_NS.6" equipped="1">
        <minTTC time="63.10" position="-7.53,10.41" value="1.71" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="66.30" position="-8.64,6.87" value="1.11" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.10" end="120.00" ego="car_EN.0" foe="walk_ES.9" equipped="1">
        <minTTC time="55.90" position="8.16,6.40" value="0.00" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="55.90" position="8.16,6.40" value="0.00" />
        <minDistance time="86.60" position="8.16,6.40" value="-0.10" />
        <contact time="55.81" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="1" times="86.58" />
    </conflict>
    <conflict begin="45.10" end="69.40" ego="car_NE.1" foe="walk_SW.2" equipped="1">
        <minTTC time="45.60" position="8.00,-20.44" value="2.90" speed="7.10" />
        <maxDRAC time="45.60" position="8.00,-20.44" value="1.23" speed="7.10" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="58.35" position="1.34,-8.00" value="8.40" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.30" end="66.80" ego="car_ES.0" foe="walk_WN.1" equipped="1">
        <minTTC time="48.00" position="-13.28,-7.69" value="2.34" speed="5.75" />
        <maxDRAC time="47.90" position="-13.42,-7.75" value="1.28" speed="6.03" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="59.10" position="1.91,-9.25" value="3.87" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.70" end="80.10" ego="car_WN.0" foe="walk_EW.4" equipped="1">
        <minTTC time="49.90" position="11.51,8.00" value="2.64" speed="4.30" />
        <maxDRAC time="49.90" position="11.51,8.00" value="0.81" speed="4.30" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="58.70" position="-0.47,8.64" value="5.92" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.80" end="108.60" ego="car_EN.0" foe="walk_NE.0" equipped="1">
        <minTTC time="88.90" position="8.80,6.53" value="0.75" speed="0.00" />
        <maxDRAC time="79.50" position="-3.56,6.72" value="0.00" speed="0.00" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.90" position="8.80,6.53" value="0.20" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.80" end="89.40" ego="car_WN.0" foe="walk_NE.0" equipped="1">
        <minTTC time="79.40" position="-3.70,6.77" value="2.67" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="85.20" position="1.86,6.72" value="1.80" />
        <minDistance time="82.23" position="0.23,6.72" value="0.72" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.90" end="85.80" ego="car_WS.0" foe="walk_SW.2" equipped="1">
        <minTTC time="65.20" position="-7.64,-7.17" value="0.65" speed="0.00" />
        <maxDRAC time="50.10" position="8.00,-14.19" value="0.47" speed="3.81" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="66.20" position="-8.85,-6.50" value="0.18" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="46.10" end="80.80" ego="car_WN.0" foe="walk_EW.1" equipped="1">
        <minTTC time="49.80" position="13.27,8.00" value="2.64" speed="5.04" />
        <maxDRAC time="49.80" position="13.27,8.00" value="0.95" speed="5.04" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="59.90" position="-0.52,8.00" value="5.28" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="46.80" end="67.00" ego="car_ES.0" foe="walk_WE.8" equipped="1">
        <minTTC time="58.80" position="-4.06,-9.28" value="1.22" speed="3.71" />
        <maxDRAC time="58.80" position="-4.06,-9.28" value="1.53" speed="3.71" />
        <PET time="63.50" position="-0.59,-9.28" value="2.20" />
        <minDistance time="63.16" position="1.99,-9.28" value="2.62" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="46.90" end="80.90" ego="car_WE.1" foe="walk_SW.0" equipped="1">
        <minTTC time="58.70" position="-11.97,-6.73" value="1.83" speed="0.00" />
        <maxDRAC time="55.30" position="-7.29,-8.02" value="0.00" speed="0.00" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="59.50" position="-13.08,-6.72" value="0.93" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="46.90" end="81.10" ego="car_WE.1" foe="walk_SW.1" equipped="1">
        <minTTC time="56.80" position="-9.44,-7.63" value="2.89" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="60.50" position="-14.20,-7.36" value="1.57" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="50.10" end="84.60" ego="car_NW.0" foe="walk_NW.10" equipped="1">
        <minTTC time="62.20" position="-7.98,10.47" value="2.10" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="63.00" position="-7.64,9.36" value="1.43" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="50.40" end="94.90" ego="car_EN.0" foe="walk_EW.2" equipped="1">
        <minTTC time="69.70" position="9.67,7.01" value="1.06" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="69.90" position="9.40,7.00" value="0.82" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="52.60" end="81.90" ego="car_ES.1" foe="walk_WN.7" equipped="0">
        <minTTC time="65.20" position="-4.94,-8.64" value="1.40" speed="3.59" />
        <maxDRAC time="65.20" position="-4.94,-8.64" value="1.28" speed="3.59" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="68.59" position="-0.23,-8.64" value="2.64" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="52.70" end="120.00" ego="car_EN.0" foe="walk_ES.0" equipped="1">
        <minTTC time="70.60" position="11.71,7.91" value="2.72" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="72.30" position="9.46,7.63" value="1.44" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="52.90" end="120.00" ego="car_WS.0" foe="walk_SW.6" equipped="1">
        <minTTC time="81.00" position="-7.29,-6.75" value="0.00" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="81.00" position="-7.29,-6.75" value="0.00" />
        <minDistance time="81.90" position="-7.36,-6.40" value="-0.33" />
        <contact time="80.97" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="53.20" end="120.00" ego="car_NW.0" foe="walk_ES.6" equipped="1">
        <minTTC time="73.90" position="-5.53,9.92" value="0.00" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="73.90" position="-5.53,9.92" value="0.00" />
        <minDistance time="73.91" position="-5.54,9.92" value="-0.04" />
        <contact time="73.81" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="53.50" end="120.00" ego="car_NW.0" foe="walk_NS.5" equipped="1">
        <minTTC time="71.70" position="-7.68,10.50" value="1.87" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="74.40" position="-8.25,7.66" value="1.14" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="53.60" end="120.00" ego="car_NW.0" foe="walk_ES.3" equipped="1">
        <minTTC time="74.30" position="-5.43,9.92" value="0.00" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="74.30" position="-5.43,9.92" value="0.00" />
        <minDistance time="74.38" position="-5.54,9.92" value="-0.04" />
        <contact time="74.28" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54.00" end="94.60" ego="car_EN.0" foe="walk_EN.7" equipped="1">
        <minTTC time="72.60" position="10.64,7.41" value="1.82" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="73.00" position="10.08,7.00" value="1.01" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="55.10" end="84.10" ego="car_ES.1" foe="walk_WS.7" equipped="0">
        <minTTC time="65.20" position="-8.67,-8.41" value="2.43" speed="3.59" />
        <maxDRAC time="65.20" position="-8.67,-8.41" value="0.74" speed="3.59" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="81.70" position="-8.00,-30.72" value="5.41" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="55.20" end="95.80" ego="car_EN.0" foe="walk_EN.3" equipped="1">
        <minTTC time="74.00" position="10.41,7.70" value="2.07" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="74.80" position="9.48,7.60" value="1.42" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="55.20" end="82.10" ego="car_ES.1" foe="walk_SW.6" equipped="0">
        <minTTC time="NA" position="NA" value="NA" speed="NA" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="78.30" position="-2.01,-7.36" value="1.90" />
        <minDistance time="75.12" position="-0.23,-7.36" value="1.36" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="55.40" end="120.00" ego="car_WS.0" foe="walk_WE.5" equipped="1">
        <minTTC time="74.20" position="-10.46,-7.73" value="2.12" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="74.30" position="-10.32,-7.37" value="1.44" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="56.50" end="97.10" ego="car_EN.0" foe="walk_EN.10" equipped="1">
        <minTTC time="75.10" position="10.68,7.41" value="1.83" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="76.00" position="9.43,7.00" value="0.83" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="57.10" end="120.00" ego="car_EN.0" foe="walk_EW.5" equipped="1">
        <minTTC time="75.30" position="11.27,7.63" value="2.27" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="86.60" position="6.40,8.00" value="1.20" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="59.20" end="120.00" ego="car_WS.0" foe="walk_WN.5" equipped="1">
        <minTTC time="79.80" position="-8.16,-6.51" value="0.00" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="79.80" position="-8.16,-6.51" value="0.00" />
        <minDistance time="79.90" position="-8.16,-6.40" value="-0.10" />
        <contact time="79.80" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="1" times="79.55" />
    </conflict>
    <conflict begin="59.50" end="104.00" ego="car_NW.0" foe="walk_EW.9" equipped="1">
        <minTTC time="80.20" position="-5.53,9.92" value="0.00" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="80.20" position="-5.53,9.92" value="0.00" />
        <minDistance time="80.21" position="-5.54,9.92" value="-0.04" />
        <contact time="80.11" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="60.10" end="104.60" ego="car_NW.0" foe="walk_EW.2" equipped="1">
        <minTTC time="80.80" position="-5.51,9.92" value="0.00" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="80.80" position="-5.51,9.92" value="0.00" />
        <minDistance time="80.82" position="-5.54,9.92" value="-0.04" />
        <contact time="80.73" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="60.30" end="100.90" ego="car_EN.0" foe="walk_EN.9" equipped="1">
        <minTTC time="77.20" position="13.03,7.37" value="2.56" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="79.80" position="9.42,7.00" value="0.83" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="61.70" end="120.00" ego="car_NW.0" foe="walk_NS.0" equipped="1">
        <minTTC time="80.60" position="-7.64,9.44" value="2.19" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.30" position="-8.00,7.33" value="0.77" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="61.70" end="120.00" ego="car_WS.0" foe="walk_WN.10" equipped="1">
        <minTTC time="82.30" position="-8.80,-6.47" value="0.10" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="82.40" position="-8.80,-6.40" value="0.08" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="62.40" end="120.00" ego="car_EN.0" foe="walk_EW.7" equipped="1">
        <minTTC time="81.80" position="9.49,7.90" value="1.99" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="82.30" position="8.97,7.87" value="1.54" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="63.30" end="91.40" ego="car_WN.1" foe="walk_ES.0" equipped="0">
        <minTTC time="86.90" position="6.40,8.64" value="2.47" speed="3.52" />
        <maxDRAC time="86.90" position="6.40,8.64" value="0.71" speed="3.52" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.28" position="6.40,8.64" value="4.01" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="65.10" end="120.00" ego="car_NW.0" foe="walk_NS.13" equipped="1">
        <minTTC time="71.80" position="-7.64,9.46" value="2.21" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="74.60" position="-8.00,6.87" value="0.55" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="65.10" end="92.80" ego="car_WS.0" foe="walk_WE.13" equipped="1">
        <minTTC time="67.10" position="-12.01,-7.88" value="2.80" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="69.00" position="-9.48,-7.61" value="1.43" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="67.70" end="91.30" ego="car_WN.1" foe="walk_EW.5" equipped="0">
        <minTTC time="86.80" position="6.40,8.00" value="2.60" speed="3.31" />
        <maxDRAC time="86.80" position="6.40,8.00" value="0.64" speed="3.31" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.17" position="6.40,8.00" value="4.10" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="69.60" end="92.50" ego="car_WN.1" foe="walk_EN.9" equipped="0">
        <minTTC time="87.90" position="7.36,17.78" value="2.85" speed="5.51" />
        <maxDRAC time="87.90" position="7.36,17.78" value="0.97" speed="5.51" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="89.80" position="7.36,20.42" value="4.77" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="69.90" end="110.50" ego="car_NW.0" foe="walk_NW.11" equipped="1">
        <minTTC time="88.80" position="-7.64,9.43" value="2.18" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.90" position="-7.61,9.47" value="1.45" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="70.00" end="120.00" ego="car_EN.0" foe="walk_EW.6" equipped="1">
        <minTTC time="88.70" position="10.60,7.39" value="1.78" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="89.60" position="9.17,7.05" value="0.81" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="70.10" end="120.00" ego="car_WS.0" foe="walk_WE.14" equipped="1">
        <minTTC time="85.00" position="-11.62,-7.38" value="2.11" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="86.60" position="-9.39,-7.00" value="0.82" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="70.60" end="91.40" ego="car_WN.1" foe="walk_EW.7" equipped="0">
        <minTTC time="87.00" position="6.40,9.28" value="2.36" speed="3.72" />
        <maxDRAC time="87.00" position="6.40,9.28" value="0.79" speed="3.72" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.95" position="6.40,9.28" value="3.92" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="71.40" end="120.00" ego="car_EN.0" foe="walk_EW.0" equipped="1">
        <minTTC time="90.90" position="9.38,7.13" value="1.09" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="91.10" position="8.95,7.18" value="0.87" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="72.40" end="113.00" ego="car_EN.0" foe="walk_EN.14" equipped="1">
        <minTTC time="90.40" position="11.47,7.87" value="2.61" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="91.90" position="9.39,7.64" value="1.43" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="74.20" end="120.00" ego="car_NW.0" foe="walk_NS.3" equipped="1">
        <minTTC time="93.10" position="-7.25,9.41" value="1.03" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="94.10" position="-7.66,7.99" value="0.79" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="74.60" end="120.00" ego="car_EN.0" foe="walk_ES.1" equipped="1">
        <minTTC time="95.30" position="8.80,6.44" value="0.09" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="95.40" position="8.80,6.40" value="0.08" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="75.30" end="120.00" ego="car_EN.0" foe="walk_EW.12" equipped="1">
        <minTTC time="92.90" position="12.01,7.38" value="2.23" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="94.80" position="9.48,7.62" value="1.43" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="75.80" end="120.00" ego="car_WS.0" foe="walk_WN.14" equipped="1">
        <minTTC time="96.10" position="-8.16,-6.90" value="0.28" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="96.20" position="-8.20,-6.87" value="0.35" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="76.10" end="120.00" ego="car_NW.0" foe="walk_NS.10" equipped="1">
        <minTTC time="94.50" position="-7.55,10.17" value="1.62" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="97.10" position="-7.66,7.99" value="0.79" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="76.60" end="117.20" ego="car_WS.0" foe="walk_WS.14" equipped="1">
        <minTTC time="95.40" position="-10.41,-7.54" value="1.88" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="95.50" position="-10.27,-7.22" value="1.28" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="77.10" end="120.00" ego="car_EN.0" foe="walk_EW.15" equipped="1">
        <minTTC time="95.40" position="11.04,7.76" value="2.34" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="96.60" position="9.37,7.64" value="1.43" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="77.50" end="120.00" ego="car_WS.0" foe="walk_WE.10" equipped="1">
        <minTTC time="97.00" position="-9.46,-7.66" value="1.70" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="96.40" position="-10.30,-7.37" value="1.43" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="77.80" end="120.00" ego="car_EN.0" foe="walk_EW.10" equipped="1">
        <minTTC time="96.60" position="10.43,7.59" value="1.95" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="96.70" position="10.29,7.25" value="1.31" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="78.10" end="118.70" ego="car_WS.0" foe="walk_WS.5" equipped="1">
        <minTTC time="97.70" position="-9.34,-7.01" value="0.95" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="97.70" position="-9.34,-7.01" value="0.82" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="78.60" end="120.00" ego="car_EN.0" foe="walk_ES.2" equipped="1">
        <minTTC time="99.70" position="7.70,6.56" value="0.00" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="99.70" position="7.70,6.56" value="0.00" />
        <minDistance time="100.00" position="7.52,6.40" value="-0.29" />
        <contact time="99.65" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="79.00" end="120.00" ego="car_NW.0" foe="walk_NS.15" equipped="1">
        <minTTC time="98.00" position="-7.00,9.38" value="1.31" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="98.60" position="-7.42,8.46" value="0.80" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="79.70" end="120.00" ego="car_WS.0" foe="walk_WE.0" equipped="1">
        <minTTC time="98.90" position="-9.77,-7.68" value="1.83" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="99.20" position="-9.46,-7.62" value="1.44" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="80.10" end="91.50" ego="car_WN.1" foe="walk_EW.16" equipped="0">
        <minTTC time="87.20" position="8.39,8.18" value="2.07" speed="4.12" />
        <maxDRAC time="87.10" position="8.51,8.11" value="0.94" speed="3.92" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.94" position="6.87,9.05" value="4.42" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="80.30" end="120.00" ego="car_NW.0" foe="walk_NS.8" equipped="1">
        <minTTC time="98.60" position="-7.60,10.30" value="1.72" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="99.90" position="-8.01,8.70" value="1.44" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="81.30" end="120.00" ego="car_NW.0" foe="walk_NS.9" equipped="1">
        <minTTC time="100.20" position="-7.14,9.46" value="0.97" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="100.50" position="-7.22,8.91" value="0.84" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="81.90" end="120.00" ego="car_NW.0" foe="walk_NE.6" equipped="1">
        <minTTC time="100.80" position="-7.24,9.40" value="1.02" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="100.90" position="-7.26,9.17" value="1.00" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="82.50" end="120.00" ego="car_NW.0" foe="walk_NS.16" equipped="1">
        <minTTC time="101.10" position="-7.42,9.83" value="1.36" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="101.40" position="-7.57,9.42" value="1.40" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.10" end="120.00" ego="car_SW.2" foe="walk_SW.3" equipped="0">
        <minTTC time="87.50" position="6.46,-8.80" value="2.79" speed="1.08" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="92.30" position="6.40,-8.80" value="3.99" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.30" end="120.00" ego="car_NE.2" foe="walk_SN.4" equipped="1">
        <minTTC time="93.20" position="7.88,-7.58" value="2.79" speed="3.91" />
        <maxDRAC time="93.20" position="7.88,-7.58" value="0.70" speed="3.91" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="7.88,-7.58" value="6.09" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.30" end="120.00" ego="car_NE.2" foe="walk_SW.12" equipped="1">
        <minTTC time="93.00" position="6.40,-8.16" value="1.96" speed="5.94" />
        <maxDRAC time="93.00" position="6.40,-8.16" value="1.52" speed="5.94" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="6.40,-8.16" value="6.32" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.30" end="120.00" ego="car_NE.2" foe="walk_WN.0" equipped="1">
        <minTTC time="119.30" position="9.92,-6.40" value="2.93" speed="2.96" />
        <maxDRAC time="119.30" position="9.92,-6.40" value="0.51" speed="2.96" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="9.92,-6.40" value="6.15" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.30" end="120.00" ego="car_WS.0" foe="walk_WN.4" equipped="1">
        <minTTC time="106.00" position="-7.14,-6.81" value="0.00" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="106.00" position="-7.14,-6.81" value="0.00" />
        <minDistance time="106.30" position="-6.97,-6.40" value="-0.41" />
        <contact time="105.99" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.70" end="120.00" ego="car_NE.2" foe="walk_SW.3" equipped="1">
        <minTTC time="93.00" position="6.40,-8.80" value="2.05" speed="5.94" />
        <maxDRAC time="93.00" position="6.40,-8.80" value="1.45" speed="5.94" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="6.40,-8.80" value="6.96" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.80" end="120.00" ego="car_NE.2" foe="walk_SN.0" equipped="1">
        <minTTC time="93.10" position="7.66,-7.99" value="2.35" speed="4.93" />
        <maxDRAC time="93.10" position="7.66,-7.99" value="1.05" speed="4.93" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="7.66,-7.99" value="6.42" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.10" end="90.60" ego="car_ES.2" foe="walk_SW.6" equipped="0">
        <minTTC time="87.20" position="-7.36,-6.40" value="1.12" speed="8.72" />
        <maxDRAC time="87.20" position="-7.36,-6.40" value="3.89" speed="8.72" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="87.95" position="-7.36,-6.40" value="5.26" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.10" end="90.70" ego="car_ES.2" foe="walk_WE.5" equipped="0">
        <minTTC time="87.40" position="-6.40,-8.64" value="0.99" speed="8.73" />
        <maxDRAC time="87.40" position="-6.40,-8.64" value="4.41" speed="8.73" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.17" position="-6.40,-8.64" value="4.01" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.10" end="120.00" ego="car_NW.0" foe="walk_NE.17" equipped="1">
        <minTTC time="92.20" position="-7.00,9.40" value="1.33" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="93.60" position="-7.88,7.58" value="0.78" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.20" end="90.50" ego="car_ES.2" foe="walk_WN.10" equipped="0">
        <minTTC time="87.10" position="-8.80,-6.40" value="1.36" speed="8.73" />
        <maxDRAC time="87.10" position="-8.80,-6.40" value="3.20" speed="8.73" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="87.96" position="-8.80,-6.40" value="6.69" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.20" end="90.60" ego="car_ES.2" foe="walk_WN.5" equipped="0">
        <minTTC time="87.20" position="-8.16,-6.40" value="1.20" speed="8.72" />
        <maxDRAC time="87.20" position="-8.16,-6.40" value="3.64" speed="8.72" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="87.96" position="-8.16,-6.40" value="6.06" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.20" end="120.00" ego="car_NE.2" foe="walk_SW.16" equipped="1">
        <minTTC time="93.20" position="8.23,-8.28" value="2.99" speed="3.91" />
        <maxDRAC time="93.20" position="8.23,-8.28" value="0.65" speed="3.91" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="8.23,-8.28" value="6.88" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.30" end="91.20" ego="car_ES.2" foe="walk_WS.9" equipped="0">
        <minTTC time="87.50" position="-8.00,-10.56" value="1.33" speed="8.73" />
        <maxDRAC time="87.50" position="-8.00,-10.56" value="3.29" speed="8.73" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.47" position="-8.00,-11.91" value="5.41" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.40" end="90.70" ego="car_ES.2" foe="walk_WE.14" equipped="0">
        <minTTC time="87.30" position="-8.34,-7.48" value="1.11" speed="8.72" />
        <maxDRAC time="87.30" position="-8.34,-7.48" value="3.94" speed="8.72" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.63" position="-6.81,-8.00" value="4.55" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.60" end="93.00" ego="car_WN.2" foe="walk_ES.0" equipped="0">
        <minTTC time="89.30" position="6.40,8.64" value="1.38" speed="6.15" />
        <maxDRAC time="89.30" position="6.40,8.64" value="2.23" speed="6.15" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="90.25" position="6.40,8.64" value="4.01" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.60" end="92.90" ego="car_WN.2" foe="walk_EW.5" equipped="0">
        <minTTC time="89.20" position="6.40,8.00" value="1.45" speed="5.98" />
        <maxDRAC time="89.20" position="6.40,8.00" value="2.06" speed="5.98" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="90.16" position="6.40,8.00" value="4.09" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.60" end="93.00" ego="car_WN.2" foe="walk_EW.7" equipped="0">
        <minTTC time="89.30" position="6.40,9.28" value="1.45" speed="6.15" />
        <maxDRAC time="89.30" position="6.40,9.28" value="2.12" speed="6.15" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="90.33" position="6.40,9.28" value="3.93" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.70" end="120.00" ego="car_SW.2" foe="walk_NE.2" equipped="0">
        <minTTC time="93.00" position="-6.40,7.52" value="2.68" speed="4.21" />
        <maxDRAC time="93.00" position="-6.40,7.52" value="0.79" speed="4.21" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="-6.40,7.52" value="5.71" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.70" end="92.80" ego="car_WN.2" foe="walk_ES.9" equipped="0">
        <minTTC time="88.90" position="8.16,6.40" value="1.96" speed="5.54" />
        <maxDRAC time="88.90" position="8.16,6.40" value="1.41" speed="5.54" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="90.04" position="8.16,6.40" value="6.06" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.80" end="120.00" ego="car_SW.2" foe="walk_NE.3" equipped="0">
        <minTTC time="92.90" position="-6.40,8.80" value="2.76" speed="4.66" />
        <maxDRAC time="92.90" position="-6.40,8.80" value="0.85" speed="4.66" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="-6.40,8.80" value="6.98" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.80" end="120.00" ego="car_SW.2" foe="walk_NE.7" equipped="0">
        <minTTC time="93.00" position="-6.40,8.16" value="2.82" speed="4.21" />
        <maxDRAC time="93.00" position="-6.40,8.16" value="0.75" speed="4.21" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="-6.40,8.16" value="6.34" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.90" end="90.60" ego="car_ES.2" foe="walk_WS.13" equipped="0">
        <minTTC time="87.10" position="-14.33,-8.00" value="1.76" speed="8.73" />
        <maxDRAC time="87.10" position="-14.33,-8.00" value="2.48" speed="8.73" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.71" position="-12.10,-8.00" value="9.78" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.90" end="93.10" ego="car_WN.2" foe="walk_EW.16" equipped="0">
        <minTTC time="89.30" position="6.87,9.28" value="1.50" speed="6.15" />
        <maxDRAC time="89.30" position="6.87,9.28" value="2.04" speed="6.15" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="90.40" position="6.40,9.92" value="3.85" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.90" end="120.00" ego="car_WS.0" foe="walk_WE.3" equipped="1">
        <minTTC time="103.50" position="-12.01,-7.80" value="2.70" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="105.40" position="-9.37,-7.64" value="1.43" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="86.00" end="94.20" ego="car_WN.2" foe="walk_EN.9" equipped="0">
        <minTTC time="90.00" position="7.36,20.70" value="2.37" speed="7.33" />
        <maxDRAC time="90.00" position="7.36,20.70" value="1.54" speed="7.33" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="91.80" position="7.36,23.20" value="4.77" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="86.20" end="92.20" ego="car_ES.2" foe="walk_WS.12" equipped="0">
        <minTTC time="88.00" position="-8.00,-25.39" value="2.51" speed="8.73" />
        <maxDRAC time="88.00" position="-8.00,-25.39" value="1.74" speed="8.73" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="90.10" position="-8.00,-28.31" value="5.41" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="86.40" end="92.90" ego="car_WN.2" foe="walk_EW.6" equipped="0">
        <minTTC time="89.00" position="10.18,7.00" value="1.80" speed="5.67" />
        <maxDRAC time="89.00" position="10.18,7.00" value="1.57" speed="5.67" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="90.76" position="7.74,7.79" value="5.52" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="86.50" end="90.40" ego="car_ES.2" foe="walk_WN.14" equipped="0">
        <minTTC time="86.90" position="-21.06,-8.00" value="2.55" speed="8.73" />
        <maxDRAC time="86.90" position="-21.06,-8.00" value="1.71" speed="8.73" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.80" position="-18.42,-8.00" value="16.10" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="86.50" end="120.00" ego="car_WS.0" foe="walk_WN.16" equipped="1">
        <minTTC time="105.80" position="-9.61,-7.59" value="1.27" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="109.20" position="-8.88,-6.69" value="0.37" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="86.60" end="90.40" ego="car_ES.2" foe="walk_WS.14" equipped="0">
        <minTTC time="86.90" position="-22.22,-8.00" value="2.66" speed="8.73" />
        <maxDRAC time="86.90" position="-22.22,-8.00" value="1.64" speed="8.73" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.80" position="-19.58,-8.00" value="17.25" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="86.60" end="92.90" ego="car_WN.2" foe="walk_EW.0" equipped="0">
        <minTTC time="89.00" position="12.02,8.00" value="2.11" speed="5.67" />
        <maxDRAC time="89.00" position="12.02,8.00" value="1.34" speed="5.67" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="90.74" position="9.60,7.22" value="7.44" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="86.80" end="90.30" ego="car_ES.2" foe="walk_WE.10" equipped="0">
        <minTTC time="86.90" position="-23.50,-8.00" value="2.78" speed="8.73" />
        <maxDRAC time="86.90" position="-23.50,-8.00" value="1.57" speed="8.73" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.80" position="-20.86,-8.00" value="18.51" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="86.80" end="92.90" ego="car_WN.2" foe="walk_EN.14" equipped="0">
        <minTTC time="89.00" position="13.42,8.00" value="2.28" speed="5.67" />
        <maxDRAC time="89.00" position="13.42,8.00" value="1.24" speed="5.67" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="90.83" position="10.87,8.00" value="8.59" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="86.90" end="90.30" ego="car_ES.2" foe="walk_WS.5" equipped="0">
        <minTTC time="86.90" position="-24.36,-8.00" value="2.86" speed="8.73" />
        <maxDRAC time="86.90" position="-24.36,-8.00" value="1.52" speed="8.73" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.80" position="-21.72,-8.00" value="19.35" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="87.00" end="120.00" ego="car_NE.2" foe="walk_SN.16" equipped="1">
        <minTTC time="93.20" position="7.49,-8.43" value="2.93" speed="3.91" />
        <maxDRAC time="93.20" position="7.49,-8.43" value="0.67" speed="3.91" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="9.92,-7.37" value="6.90" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="87.10" end="120.00" ego="car_WS.0" foe="walk_WE.12" equipped="1">
        <minTTC time="106.20" position="-9.98,-7.68" value="1.91" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="109.40" position="-6.87,-8.00" value="1.11" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="87.30" end="92.80" ego="car_WN.2" foe="walk_ES.1" equipped="0">
        <minTTC time="88.80" position="16.85,8.00" value="2.98" speed="5.43" />
        <maxDRAC time="88.80" position="16.85,8.00" value="0.91" speed="5.43" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="90.89" position="13.95,8.00" value="11.66" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="87.70" end="120.00" ego="car_SW.2" foe="walk_NS.3" equipped="0">
        <minTTC time="93.00" position="-7.30,9.54" value="2.41" speed="4.21" />
        <maxDRAC time="93.00" position="-7.30,9.54" value="0.87" speed="4.21" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="-8.64,7.33" value="6.23" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="87.70" end="120.00" ego="car_WS.0" foe="walk_WE.6" equipped="1">
        <minTTC time="106.30" position="-10.70,-7.78" value="2.25" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="107.30" position="-9.43,-7.64" value="1.44" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="88.00" end="120.00" ego="car_EN.0" foe="walk_ES.13" equipped="1">
        <minTTC time="108.90" position="8.16,6.89" value="0.27" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="110.00" position="7.52,6.87" value="0.16" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="88.30" end="120.00" ego="car_WS.0" foe="walk_WS.6" equipped="1">
        <minTTC time="106.90" position="-10.60,-7.79" value="2.23" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="107.10" position="-10.32,-7.50" value="1.56" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="89.00" end="120.00" ego="car_WS.0" foe="walk_WE.2" equipped="1">
        <minTTC time="108.00" position="-10.13,-7.68" value="1.95" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="110.80" position="-7.33,-8.14" value="1.32" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="89.50" end="120.00" ego="car_NE.2" foe="walk_SW.13" equipped="1">
        <minTTC time="93.00" position="7.99,-12.11" value="2.17" speed="5.94" />
        <maxDRAC time="93.00" position="7.99,-12.11" value="1.37" speed="5.94" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="9.57,-8.49" value="7.64" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="89.80" end="120.00" ego="car_NW.0" foe="walk_NW.15" equipped="1">
        <minTTC time="107.00" position="-7.38,11.77" value="2.20" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="108.70" position="-7.40,9.41" value="1.24" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="89.80" end="120.00" ego="car_WS.0" foe="walk_WS.2" equipped="1">
        <minTTC time="108.20" position="-10.91,-7.78" value="2.32" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="108.60" position="-10.36,-7.60" value="1.67" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="90.10" end="120.00" ego="car_NW.0" foe="walk_NS.18" equipped="1">
        <minTTC time="93.90" position="-7.18,9.42" value="0.98" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="94.50" position="-7.40,8.49" value="0.80" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="90.10" end="120.00" ego="car_WS.0" foe="walk_WN.18" equipped="1">
        <minTTC time="99.20" position="-8.37,-7.20" value="0.93" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="99.30" position="-8.16,-6.87" value="0.34" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="90.40" end="120.00" ego="car_NW.0" foe="walk_NW.7" equipped="1">
        <minTTC time="109.30" position="-7.64,9.43" value="2.18" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="109.40" position="-7.61,9.47" value="1.45" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="90.40" end="120.00" ego="car_WS.0" foe="walk_WN.11" equipped="1">
        <minTTC time="112.10" position="-7.67,-6.96" value="0.21" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="113.40" position="-6.88,-6.90" value="0.02" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="90.50" end="115.30" ego="car_NE.2" foe="walk_SE.9" equipped="1">
        <minTTC time="93.00" position="8.00,-13.76" value="2.42" speed="5.94" />
        <maxDRAC time="93.00" position="8.00,-13.76" value="1.23" speed="5.94" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="96.10" position="7.85,-9.45" value="11.76" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="90.50" end="120.00" ego="car_NW.0" foe="walk_NE.15" equipped="1">
        <minTTC time="109.40" position="-7.00,9.44" value="1.35" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="110.10" position="-7.45,8.40" value="0.80" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="91.40" end="120.00" ego="car_NE.2" foe="walk_SW.10" equipped="1">
        <minTTC time="93.00" position="8.00,-16.67" value="2.78" speed="5.94" />
        <maxDRAC time="93.00" position="8.00,-16.67" value="1.07" speed="5.94" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="9.35,-8.90" value="7.90" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="91.50" end="120.00" ego="car_NE.2" foe="walk_SN.11" equipped="1">
        <minTTC time="93.00" position="8.00,-17.52" value="2.88" speed="5.94" />
        <maxDRAC time="93.00" position="8.00,-17.52" value="1.03" speed="5.94" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="9.28,-7.37" value="6.54" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="92.30" end="120.00" ego="car_EN.0" foe="walk_ES.12" equipped="1">
        <minTTC time="112.60" position="8.16,6.90" value="0.28" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="112.70" position="8.16,6.87" value="0.34" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="92.70" end="120.00" ego="car_WS.0" foe="walk_WS.10" equipped="1">
        <minTTC time="109.70" position="-12.89,-7.72" value="2.91" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="112.30" position="-9.46,-7.62" value="1.43" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="93.70" end="120.00" ego="car_NW.0" foe="walk_NW.4" equipped="1">
        <minTTC time="111.90" position="-7.84,10.40" value="1.96" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="112.60" position="-7.86,9.43" value="1.65" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="93.80" end="120.00" ego="car_WS.0" foe="walk_WS.11" equipped="1">
        <minTTC time="111.90" position="-11.33,-7.77" value="2.45" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="113.30" position="-9.38,-7.64" value="1.43" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="94.30" end="120.00" ego="car_NW.0" foe="walk_NS.11" equipped="1">
        <minTTC time="112.90" position="-7.66,10.00" value="1.63" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="113.60" position="-7.77,9.17" value="1.45" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="94.90" end="120.00" ego="car_NW.0" foe="walk_NE.5" equipped="1">
        <minTTC time="114.30" position="-6.71,8.94" value="0.41" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="114.40" position="-6.69,8.88" value="0.36" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="95.10" end="120.00" ego="car_EN.0" foe="walk_ES.19" equipped="1">
        <minTTC time="100.80" position="8.60,6.60" value="0.28" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="100.80" position="8.60,6.60" value="0.21" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="95.10" end="120.00" ego="car_NW.0" foe="walk_NE.19" equipped="1">
        <minTTC time="111.90" position="-6.59,8.56" value="0.12" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="111.90" position="-6.59,8.56" value="0.12" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="95.50" end="120.00" ego="car_NW.0" foe="walk_NS.17" equipped="1">
        <minTTC time="114.20" position="-7.64,9.78" value="2.44" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="114.40" position="-7.75,9.50" value="1.59" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="96.60" end="120.00" ego="car_NW.0" foe="walk_NS.19" equipped="1">
        <minTTC time="115.50" position="-7.64,9.45" value="2.20" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="115.90" position="-7.80,9.11" value="1.45" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="97.40" end="120.00" ego="car_NW.0" foe="walk_NE.11" equipped="1">
        <minTTC time="115.20" position="-7.79,10.97" value="2.17" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="116.30" position="-7.67,9.44" value="1.49" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="98.20" end="120.00" ego="car_EN.0" foe="walk_ES.5" equipped="1">
        <minTTC time="118.20" position="8.77,7.32" value="1.24" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="119.30" position="8.88,6.69" value="0.37" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="98.30" end="120.00" ego="car_WS.0" foe="walk_WN.6" equipped="1">
        <minTTC time="118.20" position="-8.79,-7.33" value="1.25" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="118.30" position="-8.69,-7.30" value="0.91" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="98.80" end="120.00" ego="car_WS.0" foe="walk_WE.4" equipped="1">
        <minTTC time="118.00" position="-9.84,-7.67" value="1.85" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="118.30" position="-9.43,-7.64" value="1.44" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="99.50" end="120.00" ego="car_NW.0" foe="walk_NS.4" equipped="1">
        <minTTC time="117.70" position="-7.64,10.39" value="2.88" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="119.10" position="-7.80,9.11" value="1.45" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="99.80" end="120.00" ego="car_EN.0" foe="walk_EN.4" equipped="1">
        <minTTC time="117.40" position="12.07,7.81" value="2.73" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="118.70" position="10.27,7.69" value="1.73" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="100.10" end="120.00" ego="car_EN.0" foe="walk_EN.20" equipped="1">
        <minTTC time="107.70" position="12.47,7.82" value="2.87" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="109.20" position="10.39,7.65" value="1.72" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="100.10" end="120.00" ego="car_EN.0" foe="walk_EW.20" equipped="1">
        <minTTC time="109.60" position="10.69,7.77" value="2.24" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="110.60" position="9.40,7.64" value="1.44" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="100.40" end="120.00" ego="car_EN.0" foe="walk_ES.8" equipped="1">
        <minTTC time="120.00" position="9.37,7.51" value="1.70" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="9.37,7.51" value="1.30" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="101.00" end="120.00" ego="car_EN.0" foe="walk_EW.14" equipped="1">
        <minTTC time="120.00" position="10.16,7.37" value="1.62" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="10.16,7.37" value="1.40" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="101.70" end="120.00" ego="car_EN.0" foe="walk_ES.15" equipped="1">
        <minTTC time="119.90" position="11.16,7.97" value="2.61" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="11.02,7.92" value="2.16" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="110.10" end="120.00" ego="car_WS.0" foe="walk_WE.22" equipped="1">
        <minTTC time="112.90" position="-10.79,-7.82" value="2.32" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="113.20" position="-10.38,-7.52" value="1.60" />
        <brakeActivations value="0" times="" />
    </conflict>
</SSMLog>
