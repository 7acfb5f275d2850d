<?xml version="1.0" encoding="UTF-8"?>
<SSMLog>
    <conflict begin="2.80" end="63.10" ego="car_EN.0" foe="walk_EW.0" equipped="1">
        <minTTC time="48.70" position="1.26,8.64" value="1.80" speed="4.11" />
        <maxDRAC time="48.70" position="1.26,8.64" value="1.14" speed="4.11" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="20.10" position="10.36,7.64" value="2.10" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="5.10" end="9.10" ego="car_NE.0" foe="walk_SE.1" equipped="1">
        <minTTC time="5.30" position="8.00,-21.94" value="2.80" speed="8.14" />
        <maxDRAC time="5.30" position="8.00,-21.94" value="1.45" speed="8.14" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="7.46" position="8.00,-18.93" value="16.59" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="5.10" end="65.50" ego="car_WN.0" foe="walk_WN.1" equipped="1">
        <minTTC time="49.10" position="-0.70,7.36" value="0.91" speed="1.21" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="56.10" position="2.08,7.36" value="5.00" />
        <minDistance time="49.82" position="0.30,7.36" value="0.77" />
        <brakeActivations value="1" times="48.42" />
    </conflict>
    <conflict begin="5.80" end="10.00" ego="car_SE.0" foe="walk_EN.1" equipped="1">
        <minTTC time="7.00" position="9.21,7.87" value="2.25" speed="7.78" />
        <maxDRAC time="7.00" position="9.21,7.87" value="1.73" speed="7.78" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="7.66" position="8.56,8.52" value="12.48" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="6.80" end="11.30" ego="car_SE.0" foe="walk_EW.0" equipped="1">
        <minTTC time="7.50" position="27.87,8.00" value="2.71" speed="7.78" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="9.40" position="25.23,8.00" value="11.81" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="12.80" end="62.90" ego="car_EN.0" foe="walk_EW.1" equipped="1">
        <minTTC time="48.60" position="1.40,8.00" value="2.00" speed="3.85" />
        <maxDRAC time="48.60" position="1.40,8.00" value="0.96" speed="3.85" />
        <PET time="49.00" position="5.71,8.00" value="3.50" />
        <minDistance time="35.00" position="10.31,7.64" value="2.12" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="15.10" end="63.20" ego="car_EN.0" foe="walk_ES.3" equipped="1">
        <minTTC time="48.70" position="2.12,8.00" value="1.43" speed="4.11" />
        <maxDRAC time="48.70" position="2.12,8.00" value="1.43" speed="4.11" />
        <PET time="49.00" position="5.73,8.00" value="2.90" />
        <minDistance time="35.60" position="10.33,7.27" value="1.79" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="15.10" end="63.20" ego="car_EN.0" foe="walk_NE.3" equipped="1">
        <minTTC time="54.00" position="4.91,7.36" value="0.00" speed="0.00" />
        <maxDRAC time="48.70" position="-1.26,8.00" value="1.55" speed="4.11" />
        <PET time="54.00" position="4.91,7.36" value="0.00" />
        <minDistance time="54.70" position="5.89,7.18" value="-0.94" />
        <contact time="53.91" speed="0.00" sumoTime="54.10" sumoSpeed="0.00" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="15.10" end="76.30" ego="car_EW.0" foe="walk_NE.3" equipped="1">
        <minTTC time="57.30" position="8.79,6.53" value="1.39" speed="0.00" />
        <maxDRAC time="50.30" position="-0.23,7.65" value="0.04" speed="0.50" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="58.10" position="10.37,6.36" value="0.65" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="15.10" end="63.50" ego="car_WN.0" foe="walk_NE.3" equipped="1">
        <minTTC time="49.00" position="-0.84,8.00" value="1.31" speed="2.23" />
        <maxDRAC time="49.10" position="-0.70,8.00" value="0.42" speed="1.21" />
        <PET time="56.10" position="2.13,7.36" value="4.10" />
        <minDistance time="50.80" position="0.47,7.37" value="0.80" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="19.20" end="62.10" ego="car_WN.0" foe="walk_WN.0" equipped="1">
        <minTTC time="45.60" position="-7.52,-6.45" value="2.78" speed="1.45" />
        <maxDRAC time="45.50" position="-7.57,-6.59" value="0.13" speed="1.23" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="41.40" position="-9.93,-7.01" value="4.65" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="21.50" end="63.00" ego="car_EN.0" foe="walk_EW.4" equipped="1">
        <minTTC time="48.80" position="4.23,8.00" value="0.58" speed="4.33" />
        <maxDRAC time="48.80" position="4.23,8.00" value="3.73" speed="4.33" />
        <PET time="49.10" position="5.48,8.00" value="1.20" />
        <minDistance time="49.20" position="3.67,8.00" value="1.28" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="21.50" end="64.80" ego="car_EN.0" foe="walk_WN.1" equipped="1">
        <minTTC time="53.10" position="4.86,7.36" value="0.00" speed="0.00" />
        <maxDRAC time="48.60" position="-1.40,7.36" value="1.32" speed="3.85" />
        <PET time="53.10" position="4.86,7.36" value="0.00" />
        <minDistance time="53.80" position="5.83,7.36" value="-0.79" />
        <contact time="53.05" speed="0.00" sumoTime="53.24" sumoSpeed="0.00" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="22.40" end="63.10" ego="car_EN.0" foe="walk_EW.3" equipped="1">
        <minTTC time="48.90" position="5.44,8.64" value="0.33" speed="3.55" />
        <maxDRAC time="48.90" position="5.44,8.64" value="5.35" speed="3.55" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="49.10" position="5.16,8.64" value="0.65" />
        <brakeActivations value="1" times="48.79" />
    </conflict>
    <conflict begin="23.40" end="63.90" ego="car_WE.0" foe="walk_SW.0" equipped="1">
        <minTTC time="56.60" position="-8.82,-6.52" value="1.17" speed="0.00" />
        <maxDRAC time="55.10" position="-6.96,-7.47" value="0.00" speed="0.00" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="57.40" position="-10.40,-6.36" value="0.58" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="24.10" end="64.00" ego="car_WE.0" foe="walk_SW.3" equipped="1">
        <minTTC time="57.40" position="-10.40,-5.72" value="0.00" speed="0.00" />
        <maxDRAC time="55.10" position="-6.67,-6.90" value="0.00" speed="0.00" />
        <PET time="57.40" position="-10.40,-5.72" value="0.00" />
        <minDistance time="57.50" position="-10.40,-5.72" value="-0.04" />
        <contact time="57.35" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="24.50" end="63.20" ego="car_EN.0" foe="walk_ES.0" equipped="1">
        <minTTC time="49.20" position="7.10,8.64" value="1.02" speed="0.52" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="50.11" position="5.83,8.64" value="0.20" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="25.10" end="63.20" ego="car_EN.0" foe="walk_ES.5" equipped="1">
        <minTTC time="46.40" position="8.16,6.68" value="0.48" speed="2.19" />
        <maxDRAC time="48.80" position="3.35,8.64" value="2.33" speed="4.33" />
        <PET time="48.40" position="8.16,6.40" value="1.80" />
        <minDistance time="46.60" position="8.16,6.40" value="0.79" />
        <brakeActivations value="1" times="46.29" />
    </conflict>
    <conflict begin="25.10" end="63.40" ego="car_EN.0" foe="walk_NE.5" equipped="1">
        <minTTC time="56.60" position="5.35,8.00" value="0.00" speed="0.00" />
        <maxDRAC time="48.80" position="-1.12,8.64" value="1.76" speed="4.33" />
        <PET time="56.60" position="5.35,8.00" value="0.00" />
        <minDistance time="57.00" position="5.90,8.00" value="-0.34" />
        <contact time="56.60" speed="0.00" sumoTime="56.68" sumoSpeed="0.00" />
        <brakeActivations value="1" times="57.87" />
    </conflict>
    <conflict begin="25.10" end="77.00" ego="car_EW.0" foe="walk_NE.5" equipped="1">
        <minTTC time="59.60" position="9.10,7.09" value="2.04" speed="0.57" />
        <maxDRAC time="52.20" position="0.05,8.62" value="0.00" speed="0.00" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="60.40" position="10.39,7.00" value="1.21" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="25.10" end="63.80" ego="car_WN.0" foe="walk_NE.5" equipped="1">
        <minTTC time="49.00" position="-0.84,8.64" value="1.55" speed="2.23" />
        <maxDRAC time="49.10" position="-0.70,8.64" value="0.25" speed="1.21" />
        <PET time="56.50" position="2.33,8.64" value="2.60" />
        <minDistance time="52.30" position="0.19,8.56" value="1.98" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="27.90" end="63.50" ego="car_EN.0" foe="walk_EW.2" equipped="1">
        <minTTC time="53.50" position="6.42,8.00" value="0.00" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="53.50" position="6.42,8.00" value="0.00" />
        <minDistance time="53.90" position="5.86,8.00" value="-0.37" />
        <contact time="53.49" speed="0.00" sumoTime="53.56" sumoSpeed="0.00" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="30.10" end="64.80" ego="car_EN.0" foe="walk_EN.2" equipped="1">
        <minTTC time="52.90" position="9.41,7.00" value="1.32" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="53.00" position="9.01,7.16" value="1.06" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="30.10" end="65.10" ego="car_WE.0" foe="walk_SW.6" equipped="1">
        <minTTC time="57.40" position="-8.10,-6.84" value="2.20" speed="0.00" />
        <maxDRAC time="56.20" position="-6.92,-8.02" value="0.00" speed="0.00" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="61.10" position="-7.36,-6.40" value="0.61" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="31.60" end="64.20" ego="car_WE.0" foe="walk_SW.2" equipped="1">
        <minTTC time="59.20" position="-8.79,-6.53" value="1.19" speed="0.00" />
        <maxDRAC time="45.70" position="6.67,-8.63" value="0.15" speed="1.69" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="59.90" position="-10.23,-6.36" value="0.57" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="33.60" end="64.30" ego="car_WE.0" foe="walk_SW.1" equipped="1">
        <minTTC time="59.80" position="-8.77,-6.54" value="1.18" speed="0.92" />
        <maxDRAC time="58.50" position="-7.22,-7.48" value="0.00" speed="0.00" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="60.20" position="-9.79,-6.36" value="0.57" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="35.10" end="65.10" ego="car_EN.0" foe="walk_EN.7" equipped="1">
        <minTTC time="50.60" position="9.35,7.00" value="1.27" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="50.70" position="8.97,7.21" value="1.06" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="35.10" end="63.30" ego="car_EN.0" foe="walk_ES.7" equipped="1">
        <minTTC time="48.80" position="1.98,8.64" value="1.32" speed="4.33" />
        <maxDRAC time="48.80" position="1.98,8.64" value="1.64" speed="4.33" />
        <PET time="48.40" position="8.16,6.40" value="2.80" />
        <minDistance time="40.30" position="10.29,7.00" value="1.59" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="35.10" end="62.60" ego="car_EN.0" foe="walk_EW.7" equipped="1">
        <minTTC time="48.70" position="1.26,9.28" value="1.89" speed="4.11" />
        <maxDRAC time="48.70" position="1.26,9.28" value="1.09" speed="4.11" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="39.00" position="10.39,7.64" value="2.08" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="35.10" end="65.00" ego="car_WE.0" foe="walk_SW.7" equipped="1">
        <minTTC time="56.70" position="-8.02,-6.92" value="2.28" speed="0.00" />
        <maxDRAC time="56.30" position="-7.63,-7.31" value="0.00" speed="0.00" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="61.00" position="-8.00,-6.40" value="0.61" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="38.90" end="63.70" ego="car_WN.0" foe="walk_EW.4" equipped="1">
        <minTTC time="48.60" position="4.51,8.00" value="0.75" speed="6.19" />
        <maxDRAC time="48.50" position="4.65,8.00" value="4.58" speed="7.03" />
        <PET time="56.10" position="0.48,8.00" value="4.60" />
        <minDistance time="51.63" position="0.30,8.00" value="1.41" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="39.50" end="63.90" ego="car_WN.0" foe="walk_ES.5" equipped="1">
        <minTTC time="48.60" position="3.62,8.64" value="0.75" speed="6.19" />
        <maxDRAC time="48.60" position="3.62,8.64" value="4.10" speed="6.19" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="50.25" position="1.34,8.94" value="2.55" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="40.10" end="66.50" ego="car_WN.0" foe="walk_EN.8" equipped="1">
        <minTTC time="48.60" position="8.00,12.53" value="2.17" speed="6.19" />
        <maxDRAC time="48.60" position="8.00,12.53" value="1.42" speed="6.19" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="63.80" position="8.00,33.66" value="5.41" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="40.10" end="63.80" ego="car_WN.0" foe="walk_EW.3" equipped="1">
        <minTTC time="48.50" position="5.99,8.64" value="0.94" speed="7.03" />
        <maxDRAC time="48.40" position="6.13,8.64" value="3.77" speed="7.46" />
        <PET time="56.10" position="0.43,8.00" value="3.60" />
        <minDistance time="52.60" position="0.30,8.00" value="1.41" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="41.90" end="63.90" ego="car_WN.0" foe="walk_ES.0" equipped="1">
        <minTTC time="48.40" position="8.23,8.26" value="1.22" speed="7.46" />
        <maxDRAC time="48.40" position="8.23,8.26" value="3.07" speed="7.46" />
        <PET time="56.60" position="0.51,9.28" value="2.60" />
        <minDistance time="54.15" position="0.30,9.28" value="2.69" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="43.20" end="70.40" ego="car_SN.1" foe="walk_SW.2" equipped="1">
        <minTTC time="45.20" position="6.74,-8.90" value="1.09" speed="4.06" />
        <maxDRAC time="45.40" position="6.62,-8.64" value="0.26" speed="2.02" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="45.71" position="6.66,-8.63" value="2.75" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="43.30" end="68.50" ego="car_NS.1" foe="walk_NE.3" equipped="1">
        <minTTC time="45.10" position="-6.26,8.00" value="0.90" speed="4.73" />
        <maxDRAC time="45.10" position="-6.26,8.00" value="2.62" speed="4.73" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="45.70" position="-5.43,8.00" value="3.16" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="43.30" end="70.80" ego="car_NS.1" foe="walk_NE.5" equipped="1">
        <minTTC time="45.10" position="-6.26,8.64" value="0.77" speed="4.73" />
        <maxDRAC time="45.10" position="-6.26,8.64" value="3.09" speed="4.73" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="45.70" position="-5.43,8.64" value="2.52" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="43.40" end="66.20" ego="car_ES.0" foe="walk_WS.7" equipped="1">
        <minTTC time="47.90" position="-10.67,-7.00" value="1.96" speed="6.08" />
        <maxDRAC time="47.90" position="-10.67,-7.00" value="1.55" speed="6.08" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="50.80" position="-7.15,-9.03" value="10.56" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="43.40" end="73.10" ego="car_NE.1" foe="walk_NE.5" equipped="1">
        <minTTC time="45.50" position="-5.71,8.64" value="2.24" speed="1.86" />
        <maxDRAC time="45.60" position="-5.57,8.64" value="0.14" speed="0.84" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="48.00" position="-2.23,8.64" value="2.52" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="43.40" end="76.30" ego="car_NS.1" foe="walk_WN.1" equipped="1">
        <minTTC time="45.10" position="-6.26,7.36" value="1.04" speed="4.73" />
        <maxDRAC time="45.10" position="-6.26,7.36" value="2.28" speed="4.73" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="45.70" position="-5.43,7.36" value="3.80" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="43.40" end="79.20" ego="car_SN.1" foe="walk_ES.2" equipped="1">
        <minTTC time="45.20" position="6.32,-8.00" value="0.98" speed="4.06" />
        <maxDRAC time="45.20" position="6.32,-8.00" value="2.08" speed="4.06" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="45.80" position="5.48,-8.00" value="3.16" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="43.40" end="67.70" ego="car_SN.1" foe="walk_SW.0" equipped="1">
        <minTTC time="45.20" position="6.32,-7.36" value="1.13" speed="4.06" />
        <maxDRAC time="45.20" position="6.32,-7.36" value="1.79" speed="4.06" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="45.80" position="5.48,-7.36" value="3.80" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="43.40" end="68.60" ego="car_SN.1" foe="walk_SW.3" equipped="1">
        <minTTC time="45.20" position="6.32,-6.72" value="1.29" speed="4.06" />
        <maxDRAC time="45.20" position="6.32,-6.72" value="1.57" speed="4.06" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="45.80" position="5.48,-6.72" value="4.44" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="43.50" end="70.80" ego="car_NE.1" foe="walk_NE.3" equipped="1">
        <minTTC time="45.50" position="-5.71,8.00" value="2.24" speed="1.86" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="48.00" position="-2.23,8.00" value="3.16" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="43.50" end="77.20" ego="car_NE.1" foe="walk_WN.1" equipped="1">
        <minTTC time="45.50" position="-5.71,7.36" value="2.24" speed="1.86" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="48.00" position="-2.23,7.36" value="3.80" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="43.80" end="62.80" ego="car_SW.1" foe="walk_WN.1" equipped="1">
        <minTTC time="45.30" position="-5.99,7.36" value="1.44" speed="7.72" />
        <maxDRAC time="45.30" position="-5.99,7.36" value="2.68" speed="7.72" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="48.64" position="-1.34,7.36" value="7.76" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="43.90" end="63.30" ego="car_EN.1" foe="walk_EW.4" equipped="1">
        <minTTC time="44.70" position="9.68,7.02" value="2.46" speed="9.52" />
        <maxDRAC time="44.70" position="9.68,7.02" value="1.93" speed="9.52" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="45.80" position="8.11,7.60" value="16.33" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="43.90" end="65.00" ego="car_SW.1" foe="walk_ES.5" equipped="1">
        <minTTC time="60.70" position="-8.04,6.90" value="2.12" speed="3.33" />
        <maxDRAC time="60.70" position="-8.04,6.90" value="0.78" speed="3.33" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="61.76" position="-8.00,6.90" value="4.59" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="43.90" end="65.60" ego="car_SW.1" foe="walk_EW.0" equipped="1">
        <minTTC time="60.70" position="-8.92,9.22" value="2.70" speed="3.33" />
        <maxDRAC time="60.70" position="-8.92,9.22" value="0.62" speed="3.33" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="62.80" position="-11.05,8.03" value="5.45" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="43.90" end="65.70" ego="car_SW.1" foe="walk_EW.3" equipped="1">
        <minTTC time="60.90" position="-9.40,7.67" value="2.47" speed="3.74" />
        <maxDRAC time="60.90" position="-9.40,7.67" value="0.76" speed="3.74" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="62.70" position="-11.90,8.00" value="5.41" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="43.90" end="62.40" ego="car_SW.1" foe="walk_NE.3" equipped="1">
        <minTTC time="45.20" position="-6.12,8.00" value="1.43" speed="8.74" />
        <maxDRAC time="45.20" position="-6.12,8.00" value="3.05" speed="8.74" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="50.80" position="0.47,7.37" value="7.97" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="43.90" end="62.80" ego="car_SW.1" foe="walk_NE.5" equipped="1">
        <minTTC time="45.20" position="-6.12,8.64" value="1.50" speed="8.74" />
        <maxDRAC time="45.20" position="-6.12,8.64" value="2.91" speed="8.74" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="48.64" position="-1.34,8.64" value="9.04" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.00" end="65.00" ego="car_SW.1" foe="walk_ES.0" equipped="1">
        <minTTC time="60.60" position="-7.77,8.04" value="2.22" speed="3.16" />
        <maxDRAC time="60.50" position="-7.69,8.16" value="0.53" speed="2.97" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="61.75" position="-7.93,7.01" value="4.71" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.10" end="54.00" ego="car_WE.1" foe="walk_WN.7" equipped="1">
        <minTTC time="44.20" position="-7.65,-6.90" value="2.11" speed="13.88" />
        <maxDRAC time="44.20" position="-7.65,-6.90" value="3.30" speed="13.88" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="45.80" position="-5.32,-9.28" value="19.34" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.20" end="120.00" ego="car_SN.1" foe="walk_ES.5" equipped="1">
        <minTTC time="44.90" position="9.87,7.64" value="2.99" speed="7.12" />
        <maxDRAC time="44.90" position="9.87,7.64" value="1.19" speed="7.12" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="46.60" position="8.16,6.40" value="17.76" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.20" end="66.30" ego="car_SN.1" foe="walk_EW.4" equipped="1">
        <minTTC time="44.80" position="9.55,7.00" value="2.70" speed="8.14" />
        <maxDRAC time="44.90" position="9.41,7.00" value="1.23" speed="7.12" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="45.60" position="8.35,7.47" value="18.84" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.30" end="120.00" ego="car_NE.1" foe="walk_WN.7" equipped="1">
        <minTTC time="119.30" position="9.92,-6.40" value="2.97" speed="2.93" />
        <maxDRAC time="45.10" position="-6.29,-9.28" value="0.79" speed="5.94" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="9.92,-6.40" value="6.19" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.30" end="120.00" ego="car_NS.1" foe="walk_SW.7" equipped="1">
        <minTTC time="101.50" position="-6.76,6.85" value="2.64" speed="0.00" />
        <maxDRAC time="100.40" position="-6.98,6.10" value="0.00" speed="0.00" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="101.60" position="-7.94,8.58" value="2.83" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.40" end="120.00" ego="car_NS.1" foe="walk_SW.6" equipped="1">
        <minTTC time="100.90" position="-6.87,6.88" value="2.62" speed="0.00" />
        <maxDRAC time="100.70" position="-6.98,6.60" value="0.00" speed="0.00" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="101.00" position="-7.99,8.50" value="2.92" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.70" end="66.50" ego="car_SW.1" foe="walk_NW.2" equipped="1">
        <minTTC time="45.40" position="-8.00,17.50" value="2.67" speed="6.70" />
        <maxDRAC time="45.40" position="-8.00,17.50" value="1.25" speed="6.70" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="63.90" position="-24.15,8.00" value="5.41" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.80" end="65.00" ego="car_SW.1" foe="walk_NS.6" equipped="1">
        <minTTC time="45.30" position="-8.00,19.11" value="2.61" speed="7.72" />
        <maxDRAC time="45.30" position="-8.00,19.11" value="1.48" speed="7.72" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="61.75" position="-8.00,6.40" value="4.10" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.00" end="65.10" ego="car_SW.1" foe="walk_NS.5" equipped="1">
        <minTTC time="45.30" position="-8.00,21.32" value="2.84" speed="7.72" />
        <maxDRAC time="45.30" position="-8.00,21.32" value="1.36" speed="7.72" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="61.86" position="-8.64,6.40" value="4.01" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.10" end="67.20" ego="car_NW.1" foe="walk_NE.3" equipped="1">
        <minTTC time="45.20" position="-6.12,8.00" value="1.66" speed="16.38" />
        <maxDRAC time="45.10" position="-6.26,8.00" value="5.09" speed="17.13" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="47.40" position="-3.07,8.00" value="9.75" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.10" end="69.60" ego="car_NW.1" foe="walk_NE.5" equipped="1">
        <minTTC time="45.20" position="-6.12,8.64" value="1.62" speed="16.38" />
        <maxDRAC time="45.10" position="-6.26,8.64" value="5.20" speed="17.13" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="47.40" position="-3.07,8.64" value="9.12" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.10" end="81.00" ego="car_NW.1" foe="walk_WN.1" equipped="1">
        <minTTC time="45.10" position="-6.26,7.36" value="1.72" speed="17.13" />
        <maxDRAC time="45.10" position="-6.26,7.36" value="4.98" speed="17.13" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="47.40" position="-3.07,7.36" value="10.39" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.10" end="83.90" ego="car_SE.1" foe="walk_ES.2" equipped="1">
        <minTTC time="45.30" position="6.18,-8.00" value="1.65" speed="15.84" />
        <maxDRAC time="45.20" position="6.32,-8.00" value="4.94" speed="16.58" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="47.50" position="3.12,-8.00" value="9.74" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.10" end="69.10" ego="car_SE.1" foe="walk_SW.2" equipped="1">
        <minTTC time="45.90" position="6.40,-8.36" value="1.51" speed="11.21" />
        <maxDRAC time="45.20" position="6.74,-8.90" value="4.78" speed="16.58" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="47.60" position="4.03,-8.00" value="9.69" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.10" end="65.40" ego="car_WE.0" foe="walk_WE.9" equipped="1">
        <minTTC time="60.50" position="-10.21,-7.22" value="2.78" speed="2.40" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="60.90" position="-9.66,-7.00" value="1.21" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.10" end="65.80" ego="car_WN.0" foe="walk_EN.7" equipped="1">
        <minTTC time="48.10" position="12.83,7.36" value="1.92" speed="6.77" />
        <maxDRAC time="48.10" position="12.83,7.36" value="1.77" speed="6.77" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="62.50" position="7.36,23.13" value="4.77" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.20" end="66.40" ego="car_SE.1" foe="walk_SW.0" equipped="1">
        <minTTC time="45.30" position="6.18,-7.36" value="1.69" speed="15.84" />
        <maxDRAC time="45.20" position="6.32,-7.36" value="4.83" speed="16.58" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="47.50" position="3.12,-7.36" value="10.37" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.20" end="67.30" ego="car_SE.1" foe="walk_SW.3" equipped="1">
        <minTTC time="45.20" position="6.32,-6.72" value="1.75" speed="16.58" />
        <maxDRAC time="45.20" position="6.32,-6.72" value="4.73" speed="16.58" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="47.50" position="3.12,-6.72" value="11.01" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.20" end="103.20" ego="car_SE.1" foe="walk_SW.7" equipped="1">
        <minTTC time="45.80" position="6.35,-7.36" value="1.66" speed="11.99" />
        <maxDRAC time="45.80" position="6.35,-7.36" value="3.62" speed="11.99" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="47.53" position="3.94,-7.36" value="10.33" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.40" end="65.20" ego="car_SW.1" foe="walk_NS.3" equipped="1">
        <minTTC time="61.00" position="-9.92,7.10" value="1.71" speed="3.94" />
        <maxDRAC time="60.90" position="-9.87,7.24" value="1.01" speed="3.74" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="62.03" position="-9.92,6.40" value="3.86" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.50" end="64.50" ego="car_SW.1" foe="walk_NE.0" equipped="1">
        <minTTC time="60.30" position="-7.90,8.81" value="2.69" speed="2.60" />
        <maxDRAC time="60.30" position="-7.90,8.81" value="0.48" speed="2.60" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="61.90" position="-6.00,8.00" value="5.97" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.50" end="64.20" ego="car_WN.0" foe="walk_EW.2" equipped="1">
        <minTTC time="57.50" position="2.34,9.28" value="0.00" speed="0.00" />
        <maxDRAC time="48.10" position="13.68,8.00" value="1.65" speed="6.77" />
        <PET time="57.50" position="2.34,9.28" value="0.00" />
        <minDistance time="58.20" position="1.37,9.28" value="-0.98" />
        <contact time="57.47" speed="0.00" sumoTime="57.63" sumoSpeed="0.00" />
        <brakeActivations value="1" times="56.75" />
    </conflict>
    <conflict begin="45.80" end="65.50" ego="car_SW.1" foe="walk_NW.7" equipped="1">
        <minTTC time="60.70" position="-8.09,8.99" value="2.85" speed="3.33" />
        <maxDRAC time="60.60" position="-7.99,9.09" value="0.50" speed="3.16" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="62.66" position="-9.92,7.64" value="5.09" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="46.20" end="65.50" ego="car_WN.0" foe="walk_EN.2" equipped="1">
        <minTTC time="48.00" position="16.23,8.00" value="2.50" speed="6.51" />
        <maxDRAC time="48.00" position="16.23,8.00" value="1.30" speed="6.51" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="61.80" position="7.36,18.89" value="4.77" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="46.30" end="73.10" ego="car_ES.0" foe="walk_WS.1" equipped="1">
        <minTTC time="47.90" position="-16.42,-8.00" value="2.76" speed="6.08" />
        <maxDRAC time="47.90" position="-16.42,-8.00" value="1.10" speed="6.08" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54.90" position="-7.18,-8.99" value="10.57" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="46.60" end="120.00" ego="car_EN.1" foe="walk_ES.1" equipped="1">
        <minTTC time="81.10" position="7.76,6.73" value="0.59" speed="1.23" />
        <maxDRAC time="81.10" position="7.76,6.73" value="1.05" speed="1.23" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="81.30" position="7.65,6.45" value="0.66" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="48.00" end="78.40" ego="car_ES.0" foe="walk_SW.8" equipped="1">
        <minTTC time="70.20" position="-1.95,-7.36" value="1.07" speed="3.51" />
        <maxDRAC time="70.20" position="-1.95,-7.36" value="1.63" speed="3.51" />
        <PET time="74.60" position="-2.09,-7.36" value="4.30" />
        <minDistance time="70.60" position="-2.51,-7.36" value="2.29" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="48.10" end="79.30" ego="car_EW.0" foe="walk_NE.0" equipped="1">
        <minTTC time="73.10" position="9.15,7.06" value="2.00" speed="0.02" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="73.20" position="9.46,7.00" value="1.21" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="49.10" end="96.50" ego="car_WS.0" foe="walk_WS.6" equipped="1">
        <minTTC time="74.20" position="-11.87,-7.39" value="2.54" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="76.00" position="-9.36,-7.00" value="0.98" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="49.50" end="120.00" ego="car_WS.0" foe="walk_WN.2" equipped="1">
        <minTTC time="77.20" position="-8.80,-6.90" value="0.60" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="93.40" position="-7.62,-6.40" value="0.31" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="50.10" end="78.70" ego="car_ES.1" foe="walk_ES.10" equipped="1">
        <minTTC time="66.80" position="8.80,6.51" value="2.99" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="70.10" position="8.80,6.40" value="3.99" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="50.10" end="80.30" ego="car_EW.0" foe="walk_ES.10" equipped="1">
        <minTTC time="66.80" position="8.80,6.51" value="0.52" speed="0.10" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="76.40" position="8.80,6.40" value="0.61" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="52.70" end="78.50" ego="car_ES.0" foe="walk_WE.1" equipped="1">
        <minTTC time="70.30" position="-4.03,-8.64" value="1.12" speed="3.54" />
        <maxDRAC time="70.30" position="-4.03,-8.64" value="1.58" speed="3.54" />
        <PET time="74.90" position="-0.42,-8.64" value="2.00" />
        <minDistance time="74.48" position="1.78,-8.61" value="2.29" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54.50" end="120.00" ego="car_WS.0" foe="walk_SW.8" equipped="1">
        <minTTC time="75.20" position="-7.64,-6.40" value="0.34" speed="0.00" />
        <maxDRAC time="63.00" position="7.51,-9.38" value="0.77" speed="4.97" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="75.20" position="-7.64,-6.40" value="0.53" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="55.10" end="120.00" ego="car_WS.0" foe="walk_WN.11" equipped="1">
        <minTTC time="65.10" position="-8.80,-6.49" value="0.32" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="93.00" position="-8.80,-6.40" value="0.30" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="57.70" end="99.80" ego="car_EN.1" foe="walk_NE.4" equipped="1">
        <minTTC time="79.10" position="9.28,7.26" value="1.28" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="79.60" position="10.04,7.00" value="1.06" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="61.90" end="81.80" ego="car_EW.0" foe="walk_NS.12" equipped="1">
        <minTTC time="78.60" position="-9.84,6.98" value="0.92" speed="7.34" />
        <maxDRAC time="77.60" position="-9.10,8.00" value="1.35" speed="5.40" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="79.60" position="-9.92,6.87" value="1.08" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="64.80" end="80.80" ego="car_ES.1" foe="walk_WS.4" equipped="1">
        <minTTC time="76.40" position="-7.64,-10.13" value="2.50" speed="4.69" />
        <maxDRAC time="76.30" position="-7.64,-9.99" value="0.86" speed="4.51" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="77.64" position="-8.00,-11.85" value="5.41" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="65.80" end="104.50" ego="car_EW.1" foe="walk_NE.4" equipped="1">
        <minTTC time="79.40" position="9.77,7.07" value="2.47" speed="1.34" />
        <maxDRAC time="78.50" position="9.01,7.14" value="0.46" speed="2.31" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="86.30" position="19.36,6.96" value="1.28" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="67.00" end="80.50" ego="car_ES.1" foe="walk_WS.6" equipped="1">
        <minTTC time="76.10" position="-8.98,-7.20" value="2.30" speed="4.12" />
        <maxDRAC time="75.70" position="-9.78,-7.00" value="0.67" speed="3.37" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="78.00" position="-7.00,-9.35" value="4.62" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="67.40" end="80.00" ego="car_ES.1" foe="walk_WN.2" equipped="1">
        <minTTC time="76.00" position="-9.94,-7.41" value="2.49" speed="3.94" />
        <maxDRAC time="75.90" position="-10.08,-7.36" value="0.75" speed="3.72" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="77.10" position="-8.59,-6.60" value="6.49" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="68.10" end="120.00" ego="car_NE.1" foe="walk_SW.5" equipped="1">
        <minTTC time="93.00" position="6.40,-8.80" value="2.10" speed="5.77" />
        <maxDRAC time="92.90" position="6.40,-8.80" value="1.41" speed="5.98" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="6.40,-8.80" value="6.97" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="68.70" end="120.00" ego="car_NE.1" foe="walk_SW.12" equipped="1">
        <minTTC time="93.20" position="7.88,-7.58" value="2.90" speed="3.73" />
        <maxDRAC time="93.20" position="7.88,-7.58" value="0.64" speed="3.73" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="7.88,-7.58" value="6.12" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="69.50" end="120.00" ego="car_NE.1" foe="walk_SN.0" equipped="1">
        <minTTC time="93.10" position="7.66,-7.99" value="2.42" speed="4.75" />
        <maxDRAC time="93.10" position="7.66,-7.99" value="0.98" speed="4.75" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="7.66,-7.99" value="6.44" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="70.10" end="120.00" ego="car_WS.0" foe="walk_WN.14" equipped="1">
        <minTTC time="91.50" position="-8.16,-6.44" value="0.24" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="93.00" position="-8.16,-6.40" value="0.23" />
        <brakeActivations value="1" times="92.86" />
    </conflict>
    <conflict begin="71.20" end="120.00" ego="car_NE.1" foe="walk_SN.3" equipped="1">
        <minTTC time="93.00" position="7.45,-8.40" value="2.12" speed="5.77" />
        <maxDRAC time="93.00" position="7.45,-8.40" value="1.36" speed="5.77" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="7.45,-8.40" value="6.78" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="73.30" end="120.00" ego="car_EN.1" foe="walk_EW.10" equipped="1">
        <minTTC time="95.40" position="13.75,7.37" value="2.75" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="98.50" position="9.44,7.00" value="0.99" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="74.10" end="120.00" ego="car_WS.0" foe="walk_WN.4" equipped="1">
        <minTTC time="95.50" position="-8.16,-6.87" value="0.51" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="95.86" position="-7.94,-6.87" value="0.68" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="75.60" end="120.00" ego="car_NE.1" foe="walk_SN.12" equipped="1">
        <minTTC time="93.10" position="8.15,-8.43" value="2.55" speed="4.75" />
        <maxDRAC time="93.10" position="8.15,-8.43" value="0.93" speed="4.75" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="8.15,-8.43" value="7.02" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="80.70" end="120.00" ego="car_EN.1" foe="walk_ES.15" equipped="1">
        <minTTC time="104.20" position="8.16,6.94" value="0.60" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="102.70" position="8.87,6.69" value="0.64" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="82.00" end="120.00" ego="car_WS.0" foe="walk_WN.15" equipped="1">
        <minTTC time="103.90" position="-8.67,-6.92" value="0.65" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="103.80" position="-8.55,-6.79" value="0.66" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="83.00" end="120.00" ego="car_NE.1" foe="walk_SW.9" equipped="1">
        <minTTC time="93.00" position="7.23,-8.82" value="2.17" speed="5.77" />
        <maxDRAC time="93.00" position="7.23,-8.82" value="1.33" speed="5.77" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="7.23,-8.82" value="7.13" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="83.70" end="109.20" ego="car_EN.2" foe="walk_NE.4" equipped="1">
        <minTTC time="86.70" position="19.91,6.74" value="2.96" speed="2.13" />
        <maxDRAC time="86.70" position="19.91,6.74" value="0.36" speed="2.13" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="90.00" position="24.50,6.72" value="0.93" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.00" end="89.30" ego="car_ES.2" foe="walk_SW.8" equipped="1">
        <minTTC time="86.00" position="-6.72,-6.40" value="0.99" speed="8.90" />
        <maxDRAC time="86.00" position="-6.72,-6.40" value="4.48" speed="8.90" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="86.67" position="-6.72,-6.40" value="4.64" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.10" end="89.30" ego="car_ES.2" foe="walk_SW.6" equipped="1">
        <minTTC time="85.90" position="-7.36,-6.40" value="1.15" speed="8.90" />
        <maxDRAC time="85.90" position="-7.36,-6.40" value="3.87" speed="8.90" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="87.13" position="-7.36,-6.40" value="5.27" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.10" end="89.30" ego="car_ES.2" foe="walk_SW.7" equipped="1">
        <minTTC time="85.90" position="-8.00,-6.40" value="1.21" speed="8.90" />
        <maxDRAC time="85.90" position="-8.00,-6.40" value="3.67" speed="8.90" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="86.73" position="-8.00,-6.40" value="5.90" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.10" end="89.20" ego="car_ES.2" foe="walk_WN.11" equipped="1">
        <minTTC time="85.90" position="-8.80,-6.40" value="1.29" speed="8.90" />
        <maxDRAC time="85.90" position="-8.80,-6.40" value="3.45" speed="8.90" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="86.74" position="-8.80,-6.40" value="6.69" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.10" end="90.00" ego="car_ES.2" foe="walk_WS.2" equipped="1">
        <minTTC time="86.30" position="-8.00,-11.85" value="1.36" speed="8.89" />
        <maxDRAC time="86.30" position="-8.00,-11.85" value="3.27" speed="8.89" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="87.35" position="-8.00,-13.31" value="5.40" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.10" end="103.80" ego="car_SW.2" foe="walk_NS.3" equipped="1">
        <minTTC time="99.30" position="-9.92,6.40" value="2.90" speed="2.98" />
        <maxDRAC time="99.30" position="-9.92,6.40" value="0.51" speed="2.98" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="100.80" position="-9.92,6.40" value="3.84" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.20" end="89.30" ego="car_ES.2" foe="walk_WN.2" equipped="1">
        <minTTC time="85.90" position="-8.80,-6.87" value="1.32" speed="8.90" />
        <maxDRAC time="85.90" position="-8.80,-6.87" value="3.38" speed="8.90" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="86.76" position="-8.80,-6.87" value="6.62" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.20" end="103.70" ego="car_SW.2" foe="walk_ES.4" equipped="1">
        <minTTC time="93.20" position="-8.06,7.79" value="2.87" speed="3.89" />
        <maxDRAC time="93.20" position="-8.06,7.79" value="0.68" speed="3.89" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="100.56" position="-8.06,7.79" value="5.46" />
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
        <minTTC time="86.70" position="6.40,9.19" value="1.07" speed="7.99" />
        <maxDRAC time="86.70" position="6.40,9.19" value="3.74" speed="7.99" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.04" position="6.40,9.28" value="3.92" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.40" end="90.20" ego="car_WN.2" foe="walk_EW.16" equipped="1">
        <minTTC time="86.60" position="6.40,8.00" value="1.07" speed="7.99" />
        <maxDRAC time="86.60" position="6.40,8.00" value="3.73" speed="7.99" />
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
        <minTTC time="85.90" position="-13.43,-8.00" value="1.61" speed="8.90" />
        <maxDRAC time="85.90" position="-13.43,-8.00" value="2.76" speed="8.90" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="87.43" position="-11.30,-7.99" value="9.00" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.60" end="89.30" ego="car_ES.2" foe="walk_WN.14" equipped="1">
        <minTTC time="85.90" position="-12.57,-8.00" value="1.54" speed="8.90" />
        <maxDRAC time="85.90" position="-12.57,-8.00" value="2.89" speed="8.90" />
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
    <conflict begin="84.70" end="103.50" ego="car_SW.2" foe="walk_NE.6" equipped="1">
        <minTTC time="93.00" position="-6.40,8.16" value="1.96" speed="5.93" />
        <maxDRAC time="93.00" position="-6.40,8.16" value="1.51" speed="5.93" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="100.96" position="-6.40,8.16" value="6.07" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.80" end="120.00" ego="car_EN.1" foe="walk_ES.8" equipped="1">
        <minTTC time="109.90" position="8.66,6.92" value="0.68" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="109.80" position="8.55,6.79" value="0.71" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.80" end="89.30" ego="car_ES.2" foe="walk_WE.7" equipped="1">
        <minTTC time="85.80" position="-15.28,-8.00" value="1.86" speed="8.89" />
        <maxDRAC time="85.80" position="-15.28,-8.00" value="2.38" speed="8.89" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="87.46" position="-12.97,-8.00" value="10.67" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.80" end="103.50" ego="car_SW.2" foe="walk_NE.7" equipped="1">
        <minTTC time="93.00" position="-6.40,8.80" value="2.06" speed="5.93" />
        <maxDRAC time="93.00" position="-6.40,8.80" value="1.44" speed="5.93" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="100.97" position="-6.40,8.80" value="6.70" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.90" end="90.90" ego="car_ES.2" foe="walk_WS.4" equipped="1">
        <minTTC time="86.70" position="-8.00,-24.44" value="2.38" speed="8.89" />
        <maxDRAC time="86.70" position="-8.00,-24.44" value="1.87" speed="8.89" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.70" position="-8.00,-27.22" value="5.41" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.00" end="120.00" ego="car_EN.1" foe="walk_EN.4" equipped="1">
        <minTTC time="104.10" position="11.59,7.34" value="2.43" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="105.30" position="9.92,7.00" value="1.03" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.00" end="103.50" ego="car_SW.2" foe="walk_NE.1" equipped="1">
        <minTTC time="93.00" position="-6.40,7.52" value="1.87" speed="5.93" />
        <maxDRAC time="93.00" position="-6.40,7.52" value="1.59" speed="5.93" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="100.95" position="-6.40,7.52" value="5.43" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.00" end="90.10" ego="car_WN.2" foe="walk_EW.13" equipped="1">
        <minTTC time="86.40" position="13.90,8.00" value="1.78" speed="7.98" />
        <maxDRAC time="86.40" position="13.90,8.00" value="2.24" speed="7.98" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.10" position="11.55,8.00" value="9.26" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.10" end="120.00" ego="car_WS.0" foe="walk_WN.17" equipped="1">
        <minTTC time="96.00" position="-9.71,-6.96" value="0.97" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="96.90" position="-8.52,-6.58" value="0.45" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.40" end="89.10" ego="car_ES.2" foe="walk_WN.4" equipped="1">
        <minTTC time="85.70" position="-21.87,-8.00" value="2.55" speed="8.89" />
        <maxDRAC time="85.70" position="-21.87,-8.00" value="1.74" speed="8.89" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="87.50" position="-19.37,-8.00" value="17.00" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.50" end="113.90" ego="car_EW.2" foe="walk_NE.4" equipped="1">
        <minTTC time="86.10" position="19.08,7.07" value="2.52" speed="7.76" />
        <maxDRAC time="86.10" position="19.08,7.07" value="1.54" speed="7.76" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="94.50" position="30.76,6.72" value="0.93" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.60" end="89.00" ego="car_ES.2" foe="walk_WN.17" equipped="1">
        <minTTC time="85.70" position="-23.91,-8.00" value="2.86" speed="8.89" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="87.50" position="-21.41,-8.00" value="19.01" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.80" end="89.90" ego="car_WN.2" foe="walk_EN.9" equipped="1">
        <minTTC time="86.10" position="21.76,8.00" value="2.82" speed="7.99" />
        <maxDRAC time="86.10" position="21.76,8.00" value="1.42" speed="7.99" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.12" position="18.95,8.00" value="16.56" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="90.40" end="120.00" ego="car_NE.1" foe="walk_SW.14" equipped="1">
        <minTTC time="93.00" position="8.00,-13.51" value="2.43" speed="5.77" />
        <maxDRAC time="93.00" position="8.00,-13.51" value="1.19" speed="5.77" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="7.94,-8.85" value="7.34" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="90.40" end="103.80" ego="car_SW.2" foe="walk_NE.13" equipped="1">
        <minTTC time="93.00" position="-8.00,13.53" value="2.39" speed="5.93" />
        <maxDRAC time="93.00" position="-8.00,13.53" value="1.24" speed="5.93" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="100.80" position="-9.49,8.64" value="6.11" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="91.30" end="120.00" ego="car_NE.1" foe="walk_SN.17" equipped="1">
        <minTTC time="93.00" position="8.00,-16.28" value="2.78" speed="5.77" />
        <maxDRAC time="92.90" position="8.00,-16.42" value="1.07" speed="5.98" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="8.85,-8.48" value="7.34" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="91.40" end="103.90" ego="car_SW.2" foe="walk_NW.4" equipped="1">
        <minTTC time="93.00" position="-8.00,16.99" value="2.82" speed="5.93" />
        <maxDRAC time="93.00" position="-8.00,16.99" value="1.05" speed="5.93" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="101.50" position="-10.36,8.53" value="6.00" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="91.60" end="103.70" ego="car_SW.2" foe="walk_NE.8" equipped="1">
        <minTTC time="99.40" position="-7.80,9.11" value="2.73" speed="3.17" />
        <maxDRAC time="93.00" position="-8.00,17.86" value="1.01" speed="5.93" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="101.23" position="-8.37,8.02" value="5.65" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="98.80" end="120.00" ego="car_WS.0" foe="walk_WN.16" equipped="1">
        <minTTC time="118.80" position="-9.91,-7.38" value="2.76" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="119.80" position="-9.21,-7.18" value="1.11" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="100.10" end="120.00" ego="car_EN.1" foe="walk_ES.20" equipped="1">
        <minTTC time="101.30" position="9.86,7.04" value="1.11" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="102.30" position="8.55,6.59" value="0.51" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="101.90" end="120.00" ego="car_NE.1" foe="walk_SE.19" equipped="1">
        <minTTC time="119.80" position="10.45,-8.28" value="2.65" speed="3.92" />
        <maxDRAC time="119.80" position="10.45,-8.28" value="0.74" speed="3.92" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="10.73,-8.17" value="8.06" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="102.40" end="120.00" ego="car_NE.1" foe="walk_SW.15" equipped="1">
        <minTTC time="119.50" position="9.15,-9.30" value="2.58" speed="3.30" />
        <maxDRAC time="119.50" position="9.15,-9.30" value="0.64" speed="3.30" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="9.40,-8.81" value="7.87" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="105.10" end="120.00" ego="car_EN.1" foe="walk_EW.21" equipped="1">
        <minTTC time="115.90" position="11.39,7.39" value="2.50" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="116.70" position="10.28,7.05" value="1.10" />
        <brakeActivations value="0" times="" />
    </conflict>
</SSMLog>
