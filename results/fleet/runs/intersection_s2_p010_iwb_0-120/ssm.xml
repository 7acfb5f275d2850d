<?xml version="1.0" encoding="UTF-8"?>
<SSMLog>
    <conflict begin="3.10" end="51.20" ego="car_EN.0" foe="walk_EW.0" equipped="0">
        <minTTC time="47.40" position="3.07,8.64" value="0.57" speed="5.46" />
        <maxDRAC time="47.40" position="3.07,8.64" value="4.79" speed="5.46" />
        <PET time="47.70" position="4.32,8.64" value="1.20" />
        <minDistance time="47.73" position="2.60,8.64" value="1.48" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="5.10" end="8.30" ego="car_NE.0" foe="walk_SE.1" equipped="1">
        <minTTC time="5.30" position="8.00,-21.94" value="2.38" speed="9.80" />
        <maxDRAC time="5.30" position="8.00,-21.94" value="2.06" speed="9.80" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="6.90" position="8.00,-19.71" value="17.37" />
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
    <conflict begin="12.80" end="51.10" ego="car_EN.0" foe="walk_EW.1" equipped="0">
        <minTTC time="47.30" position="3.20,8.00" value="0.60" speed="5.46" />
        <maxDRAC time="47.30" position="3.20,8.00" value="4.56" speed="5.46" />
        <PET time="47.60" position="4.32,8.00" value="1.10" />
        <minDistance time="47.63" position="2.74,8.00" value="1.47" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="15.10" end="51.10" ego="car_EN.0" foe="walk_ES.3" equipped="0">
        <minTTC time="48.30" position="4.21,8.00" value="0.00" speed="6.09" />
        <maxDRAC time="47.60" position="4.21,8.00" value="252.19" speed="5.46" />
        <PET time="48.30" position="4.21,8.00" value="0.00" />
        <minDistance time="48.28" position="4.21,8.00" value="-0.04" />
        <contact time="48.25" speed="5.98" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="15.10" end="51.10" ego="car_EN.0" foe="walk_NE.3" equipped="0">
        <minTTC time="47.10" position="-3.48,8.00" value="1.52" speed="5.12" />
        <maxDRAC time="47.10" position="-3.48,8.00" value="1.69" speed="5.12" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="48.60" position="-2.89,8.00" value="7.05" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="15.40" end="62.90" ego="car_WS.0" foe="walk_ES.2" equipped="0">
        <minTTC time="54.30" position="-3.29,-8.02" value="2.60" speed="0.00" />
        <maxDRAC time="49.50" position="0.26,-8.00" value="0.36" speed="2.34" />
        <PET time="58.50" position="-6.21,-8.64" value="2.10" />
        <minDistance time="59.30" position="-6.72,-11.61" value="0.86" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="19.20" end="58.10" ego="car_WN.0" foe="walk_WN.0" equipped="0">
        <minTTC time="45.60" position="-7.52,-6.44" value="2.77" speed="1.45" />
        <maxDRAC time="45.50" position="-7.57,-6.58" value="0.13" speed="1.23" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="41.40" position="-9.93,-7.01" value="4.65" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="21.50" end="51.10" ego="car_EN.0" foe="walk_EW.4" equipped="0">
        <minTTC time="47.50" position="6.40,8.00" value="0.00" speed="5.46" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="47.50" position="6.40,8.00" value="0.00" />
        <minDistance time="47.70" position="6.40,8.00" value="-0.31" />
        <contact time="47.45" speed="5.46" sumoTime="47.53" sumoSpeed="5.46" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="21.50" end="51.10" ego="car_EN.0" foe="walk_WN.1" equipped="0">
        <minTTC time="47.00" position="-3.62,7.36" value="1.66" speed="4.86" />
        <maxDRAC time="47.00" position="-3.62,7.36" value="1.47" speed="4.86" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="48.55" position="-2.95,7.36" value="7.25" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="22.40" end="51.20" ego="car_EN.0" foe="walk_EW.3" equipped="0">
        <minTTC time="48.10" position="6.55,8.64" value="0.17" speed="5.70" />
        <maxDRAC time="45.60" position="9.78,7.38" value="0.12" speed="1.45" />
        <PET time="48.30" position="6.27,8.75" value="0.20" />
        <minDistance time="48.38" position="6.16,8.73" value="0.14" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="24.50" end="51.20" ego="car_EN.0" foe="walk_ES.0" equipped="0">
        <minTTC time="45.60" position="11.86,7.76" value="3.81" speed="1.45" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="49.80" position="6.26,8.64" value="1.70" />
        <minDistance time="47.30" position="9.50,7.64" value="1.50" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="25.10" end="51.20" ego="car_EN.0" foe="walk_ES.5" equipped="0">
        <minTTC time="47.60" position="5.57,8.64" value="0.00" speed="5.46" />
        <maxDRAC time="47.50" position="5.57,8.64" value="208.78" speed="5.46" />
        <PET time="47.60" position="5.57,8.64" value="0.00" />
        <minDistance time="48.00" position="5.57,8.64" value="-0.77" />
        <contact time="47.52" speed="5.46" sumoTime="47.56" sumoSpeed="5.46" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="25.10" end="51.20" ego="car_EN.0" foe="walk_NE.5" equipped="0">
        <minTTC time="47.20" position="-3.34,8.64" value="1.39" speed="5.38" />
        <maxDRAC time="47.20" position="-3.34,8.64" value="1.93" speed="5.38" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="48.65" position="-2.82,8.64" value="6.88" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="25.40" end="63.20" ego="car_WS.0" foe="walk_WS.1" equipped="0">
        <minTTC time="52.30" position="-10.30,-7.01" value="1.26" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="53.00" position="-9.05,-7.12" value="0.84" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="29.00" end="61.80" ego="car_WS.0" foe="walk_SW.0" equipped="0">
        <minTTC time="56.50" position="-8.87,-6.49" value="0.69" speed="0.00" />
        <maxDRAC time="49.40" position="0.29,-7.36" value="0.76" speed="2.79" />
        <PET time="58.20" position="-7.14,-7.38" value="3.10" />
        <minDistance time="56.50" position="-8.87,-6.49" value="0.18" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="29.70" end="61.90" ego="car_WS.0" foe="walk_SW.3" equipped="0">
        <minTTC time="54.40" position="-6.66,-6.72" value="0.00" speed="0.00" />
        <maxDRAC time="49.30" position="0.43,-6.72" value="0.94" speed="3.24" />
        <PET time="54.40" position="-6.66,-6.72" value="0.00" />
        <minDistance time="56.50" position="-8.57,-5.92" value="-0.45" />
        <contact time="54.39" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="33.20" end="60.10" ego="car_ES.0" foe="walk_SW.1" equipped="0">
        <minTTC time="53.70" position="-1.77,-7.36" value="1.86" speed="2.92" />
        <maxDRAC time="53.70" position="-1.77,-7.36" value="0.78" speed="2.92" />
        <PET time="56.30" position="-2.04,-7.36" value="2.40" />
        <minDistance time="54.50" position="-2.88,-7.36" value="2.53" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="33.60" end="51.40" ego="car_WE.0" foe="walk_SW.1" equipped="0">
        <minTTC time="47.40" position="7.20,-8.36" value="2.22" speed="5.02" />
        <maxDRAC time="47.40" position="7.20,-8.36" value="1.13" speed="5.02" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="49.00" position="4.77,-8.00" value="2.21" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="35.10" end="51.20" ego="car_EN.0" foe="walk_ES.7" equipped="0">
        <minTTC time="47.70" position="4.21,8.64" value="0.00" speed="5.46" />
        <maxDRAC time="47.60" position="4.21,8.64" value="27.09" speed="5.46" />
        <PET time="47.70" position="4.21,8.64" value="0.00" />
        <minDistance time="48.30" position="4.21,8.69" value="-0.12" />
        <contact time="47.70" speed="5.46" sumoTime="47.81" sumoSpeed="5.46" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="35.10" end="51.20" ego="car_EN.0" foe="walk_EW.7" equipped="0">
        <minTTC time="47.40" position="3.07,9.28" value="0.66" speed="5.46" />
        <maxDRAC time="47.40" position="3.07,9.28" value="4.15" speed="5.46" />
        <PET time="47.80" position="4.18,9.28" value="1.20" />
        <minDistance time="47.83" position="2.47,9.28" value="1.51" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="35.10" end="62.00" ego="car_WS.0" foe="walk_SW.6" equipped="0">
        <minTTC time="57.90" position="-7.73,-6.87" value="0.00" speed="2.52" />
        <maxDRAC time="49.40" position="2.03,-7.36" value="0.62" speed="2.79" />
        <PET time="57.90" position="-7.73,-6.87" value="0.00" />
        <minDistance time="58.40" position="-7.44,-6.40" value="-0.45" />
        <contact time="57.87" speed="2.43" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="35.10" end="62.00" ego="car_WS.0" foe="walk_SW.7" equipped="0">
        <minTTC time="57.10" position="-8.00,-6.50" value="0.00" speed="0.44" />
        <maxDRAC time="49.40" position="1.16,-7.36" value="0.68" speed="2.79" />
        <PET time="57.10" position="-8.00,-6.50" value="0.00" />
        <minDistance time="58.00" position="-8.00,-6.40" value="-0.31" />
        <contact time="57.06" speed="0.33" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="35.10" end="63.60" ego="car_WS.0" foe="walk_WS.7" equipped="0">
        <minTTC time="48.10" position="-10.39,-6.53" value="1.44" speed="4.11" />
        <maxDRAC time="47.30" position="-11.51,-7.34" value="0.41" speed="2.58" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="48.80" position="-9.42,-6.92" value="1.10" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="37.20" end="62.00" ego="car_WS.0" foe="walk_SW.2" equipped="0">
        <minTTC time="58.10" position="-7.62,-7.20" value="0.46" speed="3.04" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="57.80" position="-7.13,-7.11" value="0.50" />
        <minDistance time="58.20" position="-7.72,-7.09" value="0.14" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="38.10" end="51.10" ego="car_EN.0" foe="walk_NW.2" equipped="0">
        <minTTC time="47.10" position="-8.00,15.14" value="2.93" speed="5.12" />
        <maxDRAC time="47.10" position="-8.00,15.14" value="0.87" speed="5.12" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="48.46" position="-8.00,13.25" value="11.81" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="39.20" end="51.20" ego="car_EN.0" foe="walk_NS.6" equipped="0">
        <minTTC time="47.20" position="-8.00,16.47" value="2.81" speed="5.38" />
        <maxDRAC time="47.20" position="-8.00,16.47" value="0.96" speed="5.38" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="48.65" position="-8.00,14.46" value="11.81" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="39.20" end="62.00" ego="car_WS.0" foe="walk_SW.1" equipped="0">
        <minTTC time="56.70" position="-5.94,-7.53" value="2.71" speed="0.00" />
        <maxDRAC time="49.50" position="4.07,-8.00" value="0.38" speed="2.34" />
        <PET time="57.90" position="-6.21,-7.63" value="1.00" />
        <minDistance time="58.10" position="-7.65,-7.84" value="0.69" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="40.10" end="62.80" ego="car_WS.0" foe="walk_WS.8" equipped="0">
        <minTTC time="53.70" position="-12.99,-7.75" value="2.97" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="56.30" position="-9.38,-7.64" value="1.43" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="40.80" end="51.30" ego="car_EN.0" foe="walk_NS.5" equipped="0">
        <minTTC time="47.30" position="-8.00,18.54" value="2.85" speed="5.46" />
        <maxDRAC time="47.30" position="-8.00,18.54" value="0.96" speed="5.46" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="49.00" position="-8.00,16.18" value="11.81" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="42.30" end="51.50" ego="car_EN.0" foe="walk_NS.8" equipped="0">
        <minTTC time="47.40" position="-8.00,20.51" value="2.93" speed="5.46" />
        <maxDRAC time="47.40" position="-8.00,20.51" value="0.93" speed="5.46" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="49.20" position="-8.00,18.01" value="11.81" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="42.50" end="98.00" ego="car_SE.1" foe="walk_SN.0" equipped="0">
        <minTTC time="94.70" position="8.00,-3.64" value="0.16" speed="6.41" />
        <maxDRAC time="94.70" position="8.00,-3.64" value="19.65" speed="6.41" />
        <PET time="94.80" position="8.00,-4.26" value="0.80" />
        <minDistance time="95.39" position="8.00,-3.64" value="0.51" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="42.70" end="98.00" ego="car_SE.1" foe="walk_SN.2" equipped="0">
        <minTTC time="94.40" position="8.00,-2.00" value="0.87" speed="6.33" />
        <maxDRAC time="94.40" position="8.00,-2.00" value="3.64" speed="6.33" />
        <PET time="94.80" position="8.00,-4.36" value="2.10" />
        <minDistance time="44.40" position="8.00,-48.19" value="2.21" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="43.00" end="78.70" ego="car_WS.1" foe="walk_WS.6" equipped="0">
        <minTTC time="73.50" position="-12.84,-7.78" value="2.96" speed="0.52" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="45.00" position="-52.45,-8.00" value="2.21" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="43.30" end="69.50" ego="car_NS.1" foe="walk_NE.3" equipped="1">
        <minTTC time="45.10" position="-6.26,8.00" value="0.90" speed="4.73" />
        <maxDRAC time="45.10" position="-6.26,8.00" value="2.62" speed="4.73" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="45.70" position="-5.43,8.00" value="3.16" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="43.30" end="69.90" ego="car_NS.1" foe="walk_NE.5" equipped="1">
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
    <conflict begin="43.40" end="77.40" ego="car_NS.1" foe="walk_WN.1" equipped="1">
        <minTTC time="45.10" position="-6.26,7.36" value="1.04" speed="4.73" />
        <maxDRAC time="45.10" position="-6.26,7.36" value="2.28" speed="4.73" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="45.70" position="-5.43,7.36" value="3.80" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="43.80" end="98.00" ego="car_SE.1" foe="walk_SN.6" equipped="0">
        <minTTC time="94.40" position="8.00,-1.14" value="1.03" speed="6.33" />
        <maxDRAC time="94.40" position="8.00,-1.14" value="3.07" speed="6.33" />
        <PET time="94.80" position="8.00,-4.34" value="2.70" />
        <minDistance time="46.50" position="8.00,-24.23" value="2.21" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="43.80" end="78.30" ego="car_WS.1" foe="walk_WE.1" equipped="0">
        <minTTC time="63.70" position="-12.96,-7.77" value="2.98" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="75.00" position="-4.17,-8.64" value="4.80" />
        <minDistance time="66.30" position="-9.46,-7.62" value="1.44" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="43.90" end="96.40" ego="car_SN.1" foe="walk_SN.1" equipped="0">
        <minTTC time="47.40" position="7.19,-11.00" value="2.71" speed="1.53" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="47.40" position="7.19,-11.00" value="1.53" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.10" end="71.90" ego="car_NE.1" foe="walk_NE.3" equipped="0">
        <minTTC time="46.60" position="-4.18,8.00" value="1.20" speed="2.54" />
        <maxDRAC time="46.60" position="-4.18,8.00" value="1.06" speed="2.54" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="49.00" position="-2.33,8.00" value="2.37" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.10" end="72.30" ego="car_NE.1" foe="walk_NE.5" equipped="0">
        <minTTC time="46.70" position="-4.04,8.64" value="1.05" speed="2.07" />
        <maxDRAC time="46.70" position="-4.04,8.64" value="0.99" speed="2.07" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="49.00" position="-2.33,8.64" value="1.73" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.10" end="77.70" ego="car_NE.1" foe="walk_WN.1" equipped="0">
        <minTTC time="46.50" position="-4.32,7.36" value="1.32" speed="3.00" />
        <maxDRAC time="46.50" position="-4.32,7.36" value="1.14" speed="3.00" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="49.00" position="-2.33,7.36" value="3.01" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.20" end="62.60" ego="car_EN.1" foe="walk_EN.2" equipped="0">
        <minTTC time="52.80" position="9.55,7.20" value="1.22" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="52.90" position="9.41,7.22" value="1.03" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.20" end="117.30" ego="car_NE.1" foe="walk_ES.5" equipped="0">
        <minTTC time="52.20" position="0.19,9.27" value="2.12" speed="0.00" />
        <maxDRAC time="50.90" position="2.00,8.55" value="0.00" speed="0.00" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="53.00" position="-0.92,9.28" value="1.09" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.20" end="70.20" ego="car_SN.1" foe="walk_SW.2" equipped="0">
        <minTTC time="46.50" position="5.56,-8.00" value="1.19" speed="5.58" />
        <maxDRAC time="44.50" position="7.14,-9.79" value="3.94" speed="14.58" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="47.70" position="3.89,-8.00" value="3.17" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.30" end="117.90" ego="car_NE.1" foe="walk_ES.0" equipped="0">
        <minTTC time="53.50" position="1.35,9.23" value="2.21" speed="0.00" />
        <maxDRAC time="52.30" position="2.79,8.55" value="0.00" speed="0.00" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="55.10" position="-0.87,9.28" value="1.09" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.30" end="116.70" ego="car_NE.1" foe="walk_ES.7" equipped="0">
        <minTTC time="51.10" position="0.36,9.27" value="2.12" speed="0.00" />
        <maxDRAC time="50.00" position="1.88,8.66" value="0.00" speed="0.00" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="52.00" position="-0.90,9.28" value="1.09" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.30" end="77.00" ego="car_NE.1" foe="walk_EW.3" equipped="0">
        <minTTC time="52.70" position="0.49,9.24" value="2.19" speed="0.00" />
        <maxDRAC time="52.30" position="1.05,9.02" value="0.00" speed="0.00" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="53.70" position="-0.90,9.28" value="1.09" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.40" end="79.00" ego="car_SN.1" foe="walk_ES.2" equipped="0">
        <minTTC time="45.30" position="5.99,-8.00" value="1.51" speed="10.98" />
        <maxDRAC time="45.10" position="6.26,-8.00" value="3.75" speed="11.88" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="47.60" position="2.79,-8.00" value="3.43" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.40" end="67.60" ego="car_SN.1" foe="walk_SW.0" equipped="0">
        <minTTC time="45.20" position="6.12,-7.36" value="1.60" speed="11.43" />
        <maxDRAC time="45.10" position="6.26,-7.36" value="3.62" speed="11.88" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="47.60" position="2.79,-7.36" value="4.04" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.40" end="68.50" ego="car_SN.1" foe="walk_SW.3" equipped="0">
        <minTTC time="45.20" position="6.12,-6.72" value="1.66" speed="11.43" />
        <maxDRAC time="45.10" position="6.26,-6.72" value="3.51" speed="11.88" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="47.69" position="2.67,-6.72" value="4.65" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.40" end="96.20" ego="car_SN.1" foe="walk_SW.6" equipped="0">
        <minTTC time="46.40" position="6.20,-7.36" value="1.30" speed="6.03" />
        <maxDRAC time="46.30" position="6.34,-7.36" value="2.48" speed="6.48" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="47.80" position="4.25,-7.36" value="3.80" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.50" end="96.10" ego="car_SN.1" foe="walk_SW.7" equipped="0">
        <minTTC time="46.10" position="5.75,-7.36" value="1.34" speed="7.38" />
        <maxDRAC time="45.70" position="6.30,-7.36" value="3.20" speed="9.18" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="47.70" position="3.52,-7.36" value="3.84" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.60" end="82.00" ego="car_NE.1" foe="walk_EW.2" equipped="0">
        <minTTC time="57.40" position="2.54,9.26" value="2.44" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="59.90" position="-0.94,9.28" value="1.09" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.60" end="98.00" ego="car_SE.1" foe="walk_SN.1" equipped="0">
        <minTTC time="94.40" position="9.28,-0.29" value="1.28" speed="6.33" />
        <maxDRAC time="94.40" position="9.28,-0.29" value="2.48" speed="6.33" />
        <PET time="95.00" position="9.28,-4.04" value="3.30" />
        <minDistance time="94.96" position="9.28,0.49" value="4.48" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.80" end="60.50" ego="car_ES.1" foe="walk_ES.5" equipped="0">
        <minTTC time="46.60" position="8.16,6.40" value="2.74" speed="6.40" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="49.80" position="3.53,8.64" value="7.60" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.90" end="120.00" ego="car_SW.1" foe="walk_ES.3" equipped="0">
        <minTTC time="45.70" position="6.29,8.00" value="2.66" speed="7.69" />
        <maxDRAC time="45.80" position="6.15,8.00" value="1.18" speed="6.79" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="94.80" position="-8.64,0.71" value="6.23" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.90" end="117.50" ego="car_SW.1" foe="walk_ES.7" equipped="0">
        <minTTC time="45.70" position="6.29,8.64" value="2.71" speed="7.69" />
        <maxDRAC time="45.70" position="6.29,8.64" value="1.42" speed="7.69" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="97.52" position="-8.00,-1.50" value="5.20" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.90" end="66.80" ego="car_SW.1" foe="walk_EW.1" equipped="0">
        <minTTC time="45.50" position="5.71,8.00" value="2.31" speed="9.49" />
        <maxDRAC time="45.50" position="5.71,8.00" value="2.05" speed="9.49" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="48.00" position="2.23,8.00" value="18.16" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.00" end="68.90" ego="car_SE.1" foe="walk_SW.2" equipped="0">
        <minTTC time="45.60" position="6.81,-8.47" value="2.32" speed="10.36" />
        <maxDRAC time="45.00" position="6.78,-9.17" value="2.55" speed="12.87" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="48.50" position="2.78,-8.00" value="9.79" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.00" end="67.40" ego="car_SW.1" foe="walk_EW.0" equipped="0">
        <minTTC time="45.40" position="5.85,8.64" value="2.34" speed="10.39" />
        <maxDRAC time="45.50" position="5.71,8.64" value="2.00" speed="9.49" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="48.00" position="2.23,8.64" value="18.80" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.00" end="65.60" ego="car_SW.1" foe="walk_EW.7" equipped="0">
        <minTTC time="45.40" position="5.85,9.28" value="2.34" speed="10.39" />
        <maxDRAC time="45.50" position="5.71,9.28" value="1.94" speed="9.49" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="48.00" position="2.23,9.28" value="19.44" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.10" end="67.80" ego="car_NE.1" foe="walk_WE.2" equipped="0">
        <minTTC time="45.30" position="-5.99,-8.00" value="2.47" speed="10.90" />
        <maxDRAC time="45.30" position="-5.99,-8.00" value="2.20" speed="10.90" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="48.00" position="-2.23,-8.00" value="18.37" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.10" end="98.10" ego="car_SE.1" foe="walk_SN.9" equipped="0">
        <minTTC time="94.50" position="8.64,-2.75" value="0.66" speed="6.41" />
        <maxDRAC time="94.50" position="8.64,-2.75" value="4.83" speed="6.41" />
        <PET time="94.90" position="8.64,-4.14" value="1.40" />
        <minDistance time="94.87" position="8.64,-2.23" value="1.89" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.10" end="64.90" ego="car_WE.1" foe="walk_WN.9" equipped="0">
        <minTTC time="61.10" position="8.78,-7.97" value="2.22" speed="6.52" />
        <maxDRAC time="46.20" position="-11.87,-7.57" value="0.88" speed="6.27" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="62.40" position="8.84,-7.91" value="2.13" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.10" end="60.70" ego="car_WN.0" foe="walk_EN.7" equipped="0">
        <minTTC time="47.80" position="13.24,7.37" value="2.75" speed="5.07" />
        <maxDRAC time="47.80" position="13.24,7.37" value="0.92" speed="5.07" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="57.70" position="7.36,16.45" value="4.77" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.20" end="62.50" ego="car_ES.1" foe="walk_ES.2" equipped="0">
        <minTTC time="58.10" position="-7.16,-9.94" value="2.54" speed="4.69" />
        <maxDRAC time="57.90" position="-7.12,-9.74" value="0.76" speed="4.32" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="59.26" position="-6.72,-11.56" value="4.13" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.20" end="65.50" ego="car_NE.1" foe="walk_WE.5" equipped="0">
        <minTTC time="45.30" position="-5.99,-8.64" value="2.53" speed="10.90" />
        <maxDRAC time="45.30" position="-5.99,-8.64" value="2.15" speed="10.90" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="48.00" position="-2.23,-8.64" value="19.01" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.20" end="120.00" ego="car_NE.1" foe="walk_WN.7" equipped="0">
        <minTTC time="45.20" position="-6.14,-9.28" value="2.55" speed="11.80" />
        <maxDRAC time="45.30" position="-6.00,-9.28" value="2.10" speed="10.90" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="95.69" position="9.92,1.50" value="7.12" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.20" end="98.00" ego="car_SE.1" foe="walk_SN.4" equipped="0">
        <minTTC time="94.40" position="8.00,-0.29" value="1.19" speed="6.33" />
        <maxDRAC time="94.40" position="8.00,-0.29" value="2.66" speed="6.33" />
        <PET time="94.80" position="8.00,-4.32" value="3.30" />
        <minDistance time="95.45" position="8.00,-0.24" value="3.86" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.20" end="98.10" ego="car_SE.1" foe="walk_SN.5" equipped="0">
        <minTTC time="94.50" position="8.64,-0.24" value="0.88" speed="6.41" />
        <maxDRAC time="94.50" position="8.64,-0.24" value="3.63" speed="6.41" />
        <PET time="94.90" position="8.64,-4.18" value="3.30" />
        <minDistance time="95.55" position="8.75,-0.24" value="3.75" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.20" end="98.10" ego="car_SE.1" foe="walk_WN.7" equipped="0">
        <minTTC time="94.50" position="9.92,-0.15" value="1.22" speed="6.41" />
        <maxDRAC time="94.50" position="9.92,-0.15" value="2.62" speed="6.41" />
        <PET time="95.10" position="9.92,-4.04" value="3.40" />
        <minDistance time="95.05" position="9.92,0.62" value="4.51" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.40" end="98.10" ego="car_SE.1" foe="walk_WN.0" equipped="0">
        <minTTC time="94.50" position="9.92,-1.00" value="1.08" speed="6.41" />
        <maxDRAC time="94.50" position="9.92,-1.00" value="2.98" speed="6.41" />
        <PET time="95.10" position="9.92,-3.92" value="2.70" />
        <minDistance time="95.05" position="9.92,-0.24" value="3.66" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.50" end="98.00" ego="car_SE.1" foe="walk_WN.5" equipped="0">
        <minTTC time="94.50" position="9.28,-1.01" value="1.02" speed="6.41" />
        <maxDRAC time="94.50" position="9.28,-1.01" value="3.14" speed="6.41" />
        <PET time="95.00" position="9.28,-4.07" value="2.70" />
        <minDistance time="94.96" position="9.28,-0.37" value="3.62" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.50" end="98.10" ego="car_SE.1" foe="walk_WN.6" equipped="0">
        <minTTC time="94.40" position="8.64,-1.15" value="1.07" speed="6.33" />
        <maxDRAC time="94.40" position="8.64,-1.15" value="2.96" speed="6.33" />
        <PET time="94.90" position="8.64,-4.21" value="2.70" />
        <minDistance time="95.53" position="8.65,-0.71" value="3.31" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.50" end="59.90" ego="car_WN.0" foe="walk_EW.2" equipped="0">
        <minTTC time="56.40" position="2.66,9.33" value="0.32" speed="5.24" />
        <maxDRAC time="56.40" position="2.66,9.33" value="8.20" speed="5.24" />
        <PET time="57.50" position="2.40,9.28" value="0.20" />
        <minDistance time="56.71" position="2.66,9.33" value="0.22" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.60" end="98.10" ego="car_SE.1" foe="walk_WN.9" equipped="0">
        <minTTC time="94.60" position="9.92,-2.06" value="0.79" speed="6.41" />
        <maxDRAC time="94.60" position="9.92,-2.06" value="4.07" speed="6.41" />
        <PET time="95.10" position="9.92,-4.01" value="1.90" />
        <minDistance time="95.05" position="9.92,-1.43" value="2.46" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.60" end="96.10" ego="car_SN.1" foe="walk_ES.5" equipped="0">
        <minTTC time="45.90" position="8.65,7.57" value="2.88" speed="8.28" />
        <maxDRAC time="45.70" position="8.71,7.69" value="1.46" speed="9.18" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="93.70" position="-8.00,2.98" value="11.81" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.60" end="67.40" ego="car_SN.1" foe="walk_EW.3" equipped="0">
        <minTTC time="45.70" position="9.64,7.32" value="2.99" speed="9.18" />
        <maxDRAC time="45.80" position="9.50,7.30" value="1.33" speed="8.73" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="48.90" position="5.44,8.64" value="19.80" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.70" end="113.30" ego="car_NW.1" foe="walk_ES.7" equipped="0">
        <minTTC time="96.00" position="-8.00,0.24" value="2.96" speed="2.39" />
        <maxDRAC time="95.90" position="-8.00,0.24" value="0.41" speed="2.84" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="96.30" position="-8.00,0.19" value="6.68" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="46.20" end="64.40" ego="car_EW.1" foe="walk_ES.0" equipped="0">
        <minTTC time="60.70" position="-7.78,7.68" value="1.48" speed="6.54" />
        <maxDRAC time="60.10" position="-7.41,8.49" value="1.20" speed="5.42" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="61.72" position="-7.61,7.35" value="1.56" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="46.30" end="61.00" ego="car_ES.0" foe="walk_WS.1" equipped="0">
        <minTTC time="53.90" position="-8.17,-8.01" value="2.43" speed="3.30" />
        <maxDRAC time="53.90" position="-8.17,-8.01" value="0.68" speed="3.30" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="57.45" position="-7.36,-12.79" value="4.77" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="46.50" end="64.80" ego="car_EW.1" foe="walk_EW.3" equipped="0">
        <minTTC time="60.20" position="-8.31,8.26" value="2.41" speed="5.60" />
        <maxDRAC time="60.20" position="-8.31,8.26" value="1.16" speed="5.60" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="62.56" position="-11.31,8.00" value="2.21" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="46.70" end="79.20" ego="car_WN.1" foe="walk_NE.0" equipped="0">
        <minTTC time="63.50" position="-1.37,8.00" value="1.98" speed="1.34" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="64.65" position="0.23,8.00" value="2.00" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="46.80" end="64.90" ego="car_EW.1" foe="walk_EW.4" equipped="0">
        <minTTC time="60.30" position="-9.36,7.68" value="2.96" speed="5.79" />
        <maxDRAC time="60.00" position="-8.99,7.87" value="0.80" speed="5.24" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="62.68" position="-12.54,8.00" value="2.21" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="47.00" end="61.40" ego="car_EN.1" foe="walk_NE.3" equipped="0">
        <minTTC time="55.60" position="5.65,7.19" value="0.79" speed="0.00" />
        <maxDRAC time="51.30" position="-0.33,7.39" value="1.10" speed="3.62" />
        <PET time="57.60" position="6.98,7.46" value="0.70" />
        <minDistance time="57.50" position="7.72,7.08" value="0.12" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="47.00" end="61.40" ego="car_EN.1" foe="walk_NE.5" equipped="0">
        <minTTC time="56.50" position="6.36,7.25" value="1.53" speed="0.18" />
        <maxDRAC time="52.50" position="1.03,8.61" value="0.00" speed="0.00" />
        <PET time="57.60" position="6.99,7.46" value="0.30" />
        <minDistance time="57.60" position="7.36,7.27" value="0.05" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="47.00" end="62.40" ego="car_EN.1" foe="walk_WN.1" equipped="0">
        <minTTC time="51.60" position="1.28,7.36" value="1.62" speed="2.27" />
        <maxDRAC time="51.60" position="1.28,7.36" value="0.70" speed="2.27" />
        <PET time="57.40" position="6.84,7.36" value="1.80" />
        <minDistance time="55.60" position="6.84,7.36" value="0.48" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="47.00" end="62.70" ego="car_WE.1" foe="walk_SW.3" equipped="0">
        <minTTC time="57.70" position="-10.40,-5.78" value="1.44" speed="1.35" />
        <maxDRAC time="57.70" position="-10.40,-5.78" value="0.47" speed="1.35" />
        <PET time="58.80" position="-10.40,-5.72" value="1.20" />
        <minDistance time="58.50" position="-10.91,-6.62" value="0.85" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="47.10" end="120.00" ego="car_NW.1" foe="walk_SW.6" equipped="0">
        <minTTC time="96.10" position="-7.36,2.08" value="1.51" speed="1.94" />
        <maxDRAC time="96.10" position="-7.36,2.08" value="0.64" speed="1.94" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="99.30" position="-7.36,6.52" value="0.57" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="47.10" end="120.00" ego="car_NW.1" foe="walk_SW.7" equipped="0">
        <minTTC time="95.80" position="-7.37,0.47" value="1.55" speed="3.29" />
        <maxDRAC time="95.80" position="-7.37,0.47" value="1.06" speed="3.29" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="100.39" position="-7.89,6.64" value="1.04" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="47.20" end="63.00" ego="car_WE.1" foe="walk_SW.2" equipped="0">
        <minTTC time="59.10" position="-8.83,-6.51" value="1.13" speed="2.58" />
        <maxDRAC time="58.20" position="-7.72,-7.09" value="0.77" speed="1.97" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="59.30" position="-9.57,-6.36" value="0.57" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="48.40" end="62.80" ego="car_ES.1" foe="walk_WS.1" equipped="0">
        <minTTC time="58.40" position="-7.36,-14.11" value="2.41" speed="5.27" />
        <maxDRAC time="58.40" position="-7.36,-14.11" value="1.09" speed="5.27" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="59.90" position="-7.36,-16.20" value="4.77" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="49.10" end="98.00" ego="car_SE.1" foe="walk_SN.3" equipped="0">
        <minTTC time="94.80" position="8.00,-4.49" value="0.00" speed="6.41" />
        <maxDRAC time="94.70" position="8.00,-4.49" value="48.21" speed="6.41" />
        <PET time="94.80" position="8.00,-4.49" value="0.00" />
        <minDistance time="94.81" position="8.00,-4.49" value="-0.24" />
        <contact time="94.77" speed="6.41" sumoTime="94.82" sumoSpeed="6.41" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="49.20" end="62.40" ego="car_ES.1" foe="walk_WS.8" equipped="0">
        <minTTC time="58.00" position="-7.87,-9.21" value="1.88" speed="4.51" />
        <maxDRAC time="58.00" position="-7.87,-9.21" value="1.20" speed="4.51" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="59.00" position="-7.64,-10.31" value="5.19" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="49.30" end="78.40" ego="car_WS.1" foe="walk_SW.7" equipped="0">
        <minTTC time="62.40" position="-8.00,-6.40" value="0.00" speed="2.38" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="62.40" position="-8.00,-6.40" value="0.00" />
        <minDistance time="74.30" position="-8.00,-6.40" value="-0.31" />
        <contact time="62.35" speed="2.62" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="49.50" end="62.50" ego="car_EW.1" foe="walk_NE.3" equipped="0">
        <minTTC time="58.40" position="8.83,6.51" value="1.13" speed="2.30" />
        <maxDRAC time="51.30" position="-0.33,7.39" value="0.71" speed="4.80" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="59.00" position="10.13,6.36" value="0.57" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="49.50" end="62.50" ego="car_EW.1" foe="walk_NE.5" equipped="0">
        <minTTC time="58.70" position="8.72,6.57" value="1.22" speed="2.77" />
        <maxDRAC time="53.50" position="2.19,8.04" value="0.14" speed="1.22" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="59.40" position="10.14,6.36" value="0.57" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="49.50" end="78.40" ego="car_WS.1" foe="walk_SW.6" equipped="0">
        <minTTC time="62.30" position="-7.36,-6.40" value="0.00" speed="2.83" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="62.40" position="-7.36,-6.40" value="0.00" />
        <minDistance time="74.40" position="-7.36,-6.40" value="-0.65" />
        <contact time="62.32" speed="2.75" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="50.10" end="61.10" ego="car_ES.0" foe="walk_WS.10" equipped="0">
        <minTTC time="53.90" position="-7.57,-9.51" value="2.71" speed="3.30" />
        <maxDRAC time="53.90" position="-7.57,-9.51" value="0.61" speed="3.30" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="57.74" position="-8.00,-14.68" value="5.41" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="50.10" end="62.90" ego="car_ES.1" foe="walk_WS.10" equipped="0">
        <minTTC time="58.40" position="-8.00,-15.59" value="2.81" speed="5.27" />
        <maxDRAC time="58.40" position="-8.00,-15.59" value="0.94" speed="5.27" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="60.10" position="-8.00,-17.96" value="5.41" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="50.40" end="98.10" ego="car_SE.1" foe="walk_WN.3" equipped="0">
        <minTTC time="94.50" position="8.64,-1.86" value="0.82" speed="6.41" />
        <maxDRAC time="94.50" position="8.64,-1.86" value="3.93" speed="6.41" />
        <PET time="94.90" position="8.64,-4.23" value="2.10" />
        <minDistance time="94.94" position="8.77,-1.26" value="2.77" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="51.50" end="64.50" ego="car_EW.1" foe="walk_NS.1" equipped="0">
        <minTTC time="60.80" position="-9.81,6.40" value="1.45" speed="6.75" />
        <maxDRAC time="60.80" position="-9.81,6.40" value="2.32" speed="6.75" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="62.40" position="-9.92,6.40" value="0.61" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="55.10" end="78.40" ego="car_WS.1" foe="walk_WN.11" equipped="0">
        <minTTC time="65.10" position="-8.80,-6.49" value="0.12" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="74.10" position="-8.80,-6.40" value="0.05" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="56.00" end="98.00" ego="car_SE.1" foe="walk_ES.9" equipped="0">
        <minTTC time="94.40" position="8.64,0.29" value="0.88" speed="6.33" />
        <maxDRAC time="94.40" position="8.64,0.29" value="3.60" speed="6.33" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="95.54" position="8.64,0.26" value="4.26" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="57.70" end="78.40" ego="car_WS.1" foe="walk_SW.8" equipped="0">
        <minTTC time="61.80" position="8.00,-11.10" value="3.37" speed="5.08" />
        <maxDRAC time="61.80" position="8.00,-11.10" value="0.75" speed="5.08" />
        <PET time="74.60" position="-6.40,-8.00" value="1.20" />
        <minDistance time="74.60" position="-7.50,-7.44" value="0.28" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="58.20" end="98.00" ego="car_SE.1" foe="walk_ES.10" equipped="0">
        <minTTC time="94.40" position="8.00,0.29" value="0.85" speed="6.33" />
        <maxDRAC time="94.40" position="8.00,0.29" value="3.71" speed="6.33" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="95.45" position="8.00,0.26" value="4.35" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="60.10" end="98.10" ego="car_SE.1" foe="walk_SN.12" equipped="0">
        <minTTC time="94.80" position="8.64,-3.68" value="0.13" speed="6.41" />
        <maxDRAC time="94.80" position="8.64,-3.68" value="25.53" speed="6.41" />
        <PET time="94.90" position="8.64,-4.17" value="0.80" />
        <minDistance time="95.40" position="8.69,-3.68" value="0.40" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="60.10" end="98.10" ego="car_SE.1" foe="walk_SW.12" equipped="0">
        <minTTC time="94.50" position="8.00,-2.71" value="0.61" speed="6.41" />
        <maxDRAC time="94.50" position="8.00,-2.71" value="5.22" speed="6.41" />
        <PET time="94.80" position="8.00,-4.38" value="1.50" />
        <minDistance time="94.83" position="8.00,-2.25" value="1.94" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="60.90" end="98.10" ego="car_SE.1" foe="walk_SW.9" equipped="0">
        <minTTC time="94.90" position="8.64,-4.93" value="0.00" speed="6.41" />
        <maxDRAC time="94.80" position="8.64,-4.93" value="942.89" speed="6.41" />
        <PET time="94.90" position="8.64,-4.93" value="0.00" />
        <minDistance time="95.30" position="8.64,-4.93" value="-0.74" />
        <contact time="94.80" speed="6.41" sumoTime="94.79" sumoSpeed="6.41" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="61.70" end="120.00" ego="car_NW.1" foe="walk_NE.1" equipped="0">
        <minTTC time="96.00" position="-6.40,8.16" value="0.00" speed="2.39" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="96.00" position="-6.40,8.16" value="0.00" />
        <minDistance time="96.60" position="-6.40,8.16" value="-0.10" />
        <contact time="95.99" speed="2.43" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="63.00" end="120.00" ego="car_NW.1" foe="walk_SW.8" equipped="0">
        <minTTC time="99.50" position="-6.72,6.70" value="0.00" speed="0.00" />
        <maxDRAC time="95.80" position="-6.72,1.66" value="1.29" speed="3.29" />
        <PET time="99.50" position="-6.72,6.70" value="0.00" />
        <minDistance time="99.60" position="-6.72,6.84" value="-0.15" />
        <contact time="99.47" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="66.40" end="97.60" ego="car_NS.1" foe="walk_NE.1" equipped="1">
        <minTTC time="91.50" position="-6.52,8.07" value="0.57" speed="2.59" />
        <maxDRAC time="90.80" position="-6.94,8.16" value="0.77" speed="1.86" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="94.20" position="-6.40,8.16" value="0.61" />
        <brakeActivations value="1" times="91.42" />
    </conflict>
    <conflict begin="67.50" end="120.00" ego="car_NE.1" foe="walk_SW.5" equipped="0">
        <minTTC time="92.80" position="6.40,-8.80" value="2.84" speed="4.47" />
        <maxDRAC time="92.80" position="6.40,-8.80" value="0.79" speed="4.47" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="112.90" position="6.40,-8.80" value="7.15" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="68.90" end="120.00" ego="car_NW.1" foe="walk_WN.2" equipped="0">
        <minTTC time="102.60" position="-6.69,7.34" value="0.00" speed="0.00" />
        <maxDRAC time="96.00" position="-7.65,-0.69" value="0.57" speed="2.39" />
        <PET time="102.60" position="-6.69,7.34" value="0.00" />
        <minDistance time="103.50" position="-6.40,7.36" value="-0.33" />
        <contact time="102.52" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="70.40" end="97.60" ego="car_SE.1" foe="walk_EW.5" equipped="0">
        <minTTC time="94.10" position="6.40,8.64" value="2.56" speed="6.37" />
        <maxDRAC time="94.10" position="6.40,8.64" value="1.24" speed="6.37" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="95.42" position="6.40,8.64" value="12.88" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="70.90" end="120.00" ego="car_NW.1" foe="walk_NW.4" equipped="0">
        <minTTC time="97.90" position="-7.01,10.18" value="1.22" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="98.50" position="-7.00,9.35" value="0.81" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="71.10" end="98.00" ego="car_SE.1" foe="walk_ES.1" equipped="0">
        <minTTC time="94.40" position="7.36,0.29" value="0.82" speed="6.33" />
        <maxDRAC time="94.40" position="7.36,0.29" value="3.84" speed="6.33" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="95.46" position="7.36,0.14" value="4.38" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="71.50" end="120.00" ego="car_NW.1" foe="walk_NE.8" equipped="0">
        <minTTC time="97.00" position="-7.37,12.30" value="2.32" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="99.10" position="-7.64,9.38" value="1.43" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="74.00" end="120.00" ego="car_NW.1" foe="walk_NS.10" equipped="0">
        <minTTC time="99.50" position="-7.37,12.21" value="2.29" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="101.60" position="-7.08,9.12" value="0.82" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="75.10" end="120.00" ego="car_NW.1" foe="walk_NS.4" equipped="0">
        <minTTC time="102.20" position="-7.48,10.01" value="1.69" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="102.30" position="-7.47,9.87" value="1.40" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="75.10" end="97.60" ego="car_SE.1" foe="walk_EW.15" equipped="0">
        <minTTC time="94.10" position="6.40,9.28" value="2.66" speed="6.37" />
        <maxDRAC time="94.10" position="6.40,9.28" value="1.20" speed="6.37" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="94.95" position="6.40,9.28" value="13.51" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="76.30" end="120.00" ego="car_NW.1" foe="walk_NW.5" equipped="0">
        <minTTC time="103.80" position="-7.26,9.51" value="1.28" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="103.90" position="-7.26,9.37" value="1.07" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="76.50" end="97.00" ego="car_SN.1" foe="walk_EW.13" equipped="0">
        <minTTC time="93.50" position="6.42,9.80" value="1.12" speed="7.34" />
        <maxDRAC time="93.50" position="6.42,9.80" value="3.28" speed="7.34" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="94.50" position="6.40,9.92" value="0.61" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="80.10" end="97.60" ego="car_SE.1" foe="walk_EW.16" equipped="0">
        <minTTC time="94.10" position="6.40,8.00" value="2.46" speed="6.37" />
        <maxDRAC time="94.10" position="6.40,8.00" value="1.30" speed="6.37" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="95.42" position="6.40,8.00" value="12.25" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="80.70" end="120.00" ego="car_NW.1" foe="walk_WN.14" equipped="0">
        <minTTC time="103.90" position="-6.65,8.59" value="0.34" speed="0.00" />
        <maxDRAC time="95.90" position="-7.90,-1.19" value="0.46" speed="2.84" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="104.10" position="-6.51,8.83" value="0.19" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="81.00" end="120.00" ego="car_NW.1" foe="walk_NE.2" equipped="0">
        <minTTC time="109.70" position="-6.44,8.80" value="0.08" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="109.80" position="-6.40,8.80" value="0.08" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="81.60" end="98.50" ego="car_NS.1" foe="walk_WN.4" equipped="1">
        <minTTC time="94.50" position="-9.57,-7.57" value="2.85" speed="4.70" />
        <maxDRAC time="94.00" position="-10.33,-7.64" value="0.55" speed="3.71" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="96.43" position="-7.81,-5.58" value="2.02" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="81.60" end="120.00" ego="car_NW.1" foe="walk_NE.14" equipped="0">
        <minTTC time="108.40" position="-7.91,10.48" value="2.32" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="109.20" position="-7.61,9.48" value="1.43" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="82.10" end="97.60" ego="car_SE.1" foe="walk_EW.13" equipped="0">
        <minTTC time="94.10" position="6.40,9.92" value="2.76" speed="6.37" />
        <maxDRAC time="94.10" position="6.40,9.92" value="1.15" speed="6.37" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="94.95" position="6.40,9.92" value="14.14" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="82.70" end="120.00" ego="car_NE.2" foe="walk_NE.2" equipped="0">
        <minTTC time="109.70" position="-6.44,8.80" value="2.94" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="112.00" position="-6.40,8.80" value="3.99" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="82.70" end="120.00" ego="car_NW.1" foe="walk_NS.7" equipped="0">
        <minTTC time="109.30" position="-7.90,10.65" value="2.37" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="110.20" position="-7.64,9.40" value="1.43" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="82.80" end="120.00" ego="car_SE.2" foe="walk_SE.11" equipped="0">
        <minTTC time="116.50" position="7.36,-11.24" value="1.96" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="117.20" position="7.03,-10.27" value="1.10" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="83.00" end="120.00" ego="car_SE.2" foe="walk_SW.15" equipped="0">
        <minTTC time="115.20" position="7.75,-10.52" value="2.16" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="115.30" position="7.35,-10.38" value="1.43" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="83.10" end="120.00" ego="car_SW.1" foe="walk_NE.1" equipped="0">
        <minTTC time="92.80" position="-6.40,8.16" value="2.81" speed="4.22" />
        <maxDRAC time="92.80" position="-6.40,8.16" value="0.75" speed="4.22" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="107.30" position="-6.40,8.16" value="6.53" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="83.10" end="120.00" ego="car_SW.2" foe="walk_SW.4" equipped="0">
        <minTTC time="105.20" position="6.41,-8.16" value="2.98" speed="0.01" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="107.23" position="6.40,-8.16" value="4.08" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="83.30" end="120.00" ego="car_SE.2" foe="walk_SE.9" equipped="0">
        <minTTC time="111.60" position="7.01,-9.71" value="1.07" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="111.80" position="7.00,-9.43" value="0.83" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="83.60" end="120.00" ego="car_SE.2" foe="walk_SW.11" equipped="0">
        <minTTC time="108.20" position="7.58,-9.50" value="1.64" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="109.30" position="7.69,-7.94" value="1.07" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="83.70" end="120.00" ego="car_SE.2" foe="walk_SE.16" equipped="0">
        <minTTC time="106.20" position="7.97,-10.52" value="2.40" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="107.10" position="7.62,-9.46" value="1.43" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.00" end="120.00" ego="car_SE.2" foe="walk_SW.4" equipped="0">
        <minTTC time="105.20" position="6.41,-8.16" value="0.00" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="105.20" position="6.41,-8.16" value="0.00" />
        <minDistance time="105.30" position="6.40,-8.16" value="-0.10" />
        <contact time="105.13" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.10" end="120.00" ego="car_SE.2" foe="walk_SN.8" equipped="0">
        <minTTC time="101.30" position="7.41,-11.87" value="2.22" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="103.10" position="7.05,-9.18" value="0.80" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.90" end="120.00" ego="car_SE.2" foe="walk_SW.14" equipped="0">
        <minTTC time="98.80" position="8.63,-5.70" value="2.11" speed="1.96" />
        <maxDRAC time="98.80" position="8.63,-5.70" value="0.46" speed="1.96" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="99.00" position="8.52,-5.42" value="2.25" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.00" end="90.40" ego="car_ES.2" foe="walk_SW.8" equipped="0">
        <minTTC time="87.20" position="-6.72,-6.40" value="0.98" speed="8.89" />
        <maxDRAC time="87.20" position="-6.72,-6.40" value="4.52" speed="8.89" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="87.86" position="-6.72,-6.40" value="4.64" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.10" end="90.40" ego="car_ES.2" foe="walk_SW.6" equipped="0">
        <minTTC time="87.10" position="-7.36,-6.40" value="1.14" speed="8.90" />
        <maxDRAC time="87.10" position="-7.36,-6.40" value="3.90" speed="8.90" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="87.87" position="-7.36,-6.40" value="5.27" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.10" end="90.40" ego="car_ES.2" foe="walk_SW.7" equipped="0">
        <minTTC time="87.10" position="-8.00,-6.40" value="1.20" speed="8.90" />
        <maxDRAC time="87.10" position="-8.00,-6.40" value="3.70" speed="8.90" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.33" position="-8.00,-6.40" value="5.91" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.20" end="90.40" ego="car_ES.2" foe="walk_WN.11" equipped="0">
        <minTTC time="87.10" position="-8.80,-6.40" value="1.28" speed="8.90" />
        <maxDRAC time="87.10" position="-8.80,-6.40" value="3.48" speed="8.90" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="87.94" position="-8.80,-6.40" value="6.69" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.20" end="90.50" ego="car_ES.2" foe="walk_WN.2" equipped="0">
        <minTTC time="87.10" position="-8.80,-6.87" value="1.31" speed="8.90" />
        <maxDRAC time="87.10" position="-8.80,-6.87" value="3.41" speed="8.90" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="87.95" position="-8.80,-6.87" value="6.62" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.20" end="91.30" ego="car_ES.2" foe="walk_WS.2" equipped="0">
        <minTTC time="87.60" position="-8.00,-13.66" value="1.42" speed="8.89" />
        <maxDRAC time="87.60" position="-8.00,-13.66" value="3.12" speed="8.89" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.80" position="-8.00,-15.32" value="5.41" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.20" end="91.20" ego="car_WN.2" foe="walk_EW.16" equipped="0">
        <minTTC time="87.70" position="6.40,8.00" value="1.04" speed="7.99" />
        <maxDRAC time="87.70" position="6.40,8.00" value="3.85" speed="7.99" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.47" position="6.40,8.00" value="4.09" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.20" end="91.30" ego="car_WN.2" foe="walk_EW.5" equipped="0">
        <minTTC time="87.70" position="6.40,8.64" value="1.09" speed="7.99" />
        <maxDRAC time="87.70" position="6.40,8.64" value="3.66" speed="7.99" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.56" position="6.40,8.64" value="4.01" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.30" end="91.00" ego="car_WN.2" foe="walk_ES.1" equipped="0">
        <minTTC time="87.50" position="7.52,6.40" value="1.23" speed="7.99" />
        <maxDRAC time="87.50" position="7.52,6.40" value="3.24" speed="7.99" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.34" position="7.52,6.40" value="5.43" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.30" end="91.00" ego="car_WN.2" foe="walk_ES.10" equipped="0">
        <minTTC time="87.50" position="8.16,6.40" value="1.30" speed="7.99" />
        <maxDRAC time="87.50" position="8.16,6.40" value="3.07" speed="7.99" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.34" position="8.16,6.40" value="6.06" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.30" end="91.30" ego="car_WN.2" foe="walk_EW.15" equipped="0">
        <minTTC time="87.70" position="6.40,9.28" value="1.15" speed="7.99" />
        <maxDRAC time="87.70" position="6.40,9.28" value="3.48" speed="7.99" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.64" position="6.40,9.28" value="3.93" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.40" end="91.60" ego="car_ES.2" foe="walk_WS.0" equipped="0">
        <minTTC time="87.70" position="-8.00,-17.83" value="1.79" speed="8.89" />
        <maxDRAC time="87.70" position="-8.00,-17.83" value="2.49" speed="8.89" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="89.20" position="-8.00,-19.91" value="5.41" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.40" end="91.00" ego="car_WN.2" foe="walk_ES.9" equipped="0">
        <minTTC time="87.40" position="8.80,6.40" value="1.47" speed="7.99" />
        <maxDRAC time="87.40" position="8.80,6.40" value="2.72" speed="7.99" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.35" position="8.80,6.40" value="6.69" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.60" end="90.50" ego="car_ES.2" foe="walk_WN.14" equipped="0">
        <minTTC time="87.20" position="-10.76,-8.00" value="1.29" speed="8.89" />
        <maxDRAC time="87.20" position="-10.76,-8.00" value="3.44" speed="8.89" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.48" position="-8.98,-7.26" value="6.77" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.70" end="90.60" ego="car_ES.2" foe="walk_WE.3" equipped="0">
        <minTTC time="87.10" position="-11.76,-8.00" value="1.46" speed="8.90" />
        <maxDRAC time="87.10" position="-11.76,-8.00" value="3.04" speed="8.90" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.57" position="-9.71,-7.64" value="7.48" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.70" end="90.60" ego="car_ES.2" foe="walk_WS.3" equipped="0">
        <minTTC time="87.10" position="-12.61,-8.00" value="1.53" speed="8.90" />
        <maxDRAC time="87.10" position="-12.61,-8.00" value="2.90" speed="8.90" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.60" position="-10.53,-7.98" value="8.23" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.80" end="90.60" ego="car_ES.2" foe="walk_WE.7" equipped="0">
        <minTTC time="87.10" position="-13.47,-8.00" value="1.61" speed="8.90" />
        <maxDRAC time="87.10" position="-13.47,-8.00" value="2.77" speed="8.90" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.62" position="-11.35,-8.00" value="9.05" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.80" end="92.00" ego="car_ES.2" foe="walk_WS.6" equipped="0">
        <minTTC time="87.90" position="-7.36,-23.11" value="2.17" speed="8.89" />
        <maxDRAC time="87.90" position="-7.36,-23.11" value="2.05" speed="8.89" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="89.70" position="-7.36,-25.61" value="4.77" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.90" end="91.30" ego="car_WN.2" foe="walk_EW.13" equipped="0">
        <minTTC time="87.50" position="12.37,8.00" value="1.62" speed="7.99" />
        <maxDRAC time="87.50" position="12.37,8.00" value="2.47" speed="7.99" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="89.10" position="10.16,7.64" value="7.93" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="86.30" end="92.20" ego="car_ES.2" foe="walk_WS.4" equipped="0">
        <minTTC time="87.90" position="-8.00,-26.11" value="2.58" speed="8.89" />
        <maxDRAC time="87.90" position="-8.00,-26.11" value="1.73" speed="8.89" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="90.00" position="-8.00,-29.03" value="5.41" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="86.40" end="90.40" ego="car_ES.2" foe="walk_WN.4" equipped="0">
        <minTTC time="86.90" position="-20.20,-8.00" value="2.39" speed="8.90" />
        <maxDRAC time="86.90" position="-20.20,-8.00" value="1.86" speed="8.90" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.70" position="-17.70,-8.00" value="15.37" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="86.50" end="120.00" ego="car_SW.1" foe="walk_WN.12" equipped="0">
        <minTTC time="107.00" position="-7.36,-1.14" value="1.51" speed="1.13" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="107.99" position="-7.36,0.23" value="1.36" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="86.60" end="90.30" ego="car_ES.2" foe="walk_WE.4" equipped="0">
        <minTTC time="86.90" position="-22.71,-8.00" value="2.62" speed="8.90" />
        <maxDRAC time="86.90" position="-22.71,-8.00" value="1.70" speed="8.90" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.70" position="-20.21,-8.00" value="17.84" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="86.60" end="90.30" ego="car_ES.2" foe="walk_WN.17" equipped="0">
        <minTTC time="86.90" position="-22.24,-8.00" value="2.57" speed="8.90" />
        <maxDRAC time="86.90" position="-22.24,-8.00" value="1.73" speed="8.90" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.70" position="-19.74,-8.00" value="17.38" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="86.70" end="91.00" ego="car_WN.2" foe="walk_EN.9" equipped="0">
        <minTTC time="87.20" position="20.23,8.00" value="2.64" speed="7.99" />
        <maxDRAC time="87.20" position="20.23,8.00" value="1.51" speed="7.99" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="89.20" position="17.45,8.00" value="15.09" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="87.00" end="120.00" ego="car_NW.1" foe="walk_NW.12" equipped="0">
        <minTTC time="113.80" position="-7.69,10.50" value="2.09" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="113.90" position="-7.30,10.36" value="1.38" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="87.20" end="120.00" ego="car_NW.1" foe="walk_WN.4" equipped="0">
        <minTTC time="108.70" position="-6.72,6.96" value="0.00" speed="0.00" />
        <maxDRAC time="95.90" position="-8.00,-6.31" value="0.43" speed="2.84" />
        <PET time="108.70" position="-6.72,6.96" value="0.00" />
        <minDistance time="108.80" position="-6.58,6.90" value="-0.28" />
        <contact time="108.60" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="87.50" end="97.70" ego="car_SE.1" foe="walk_EN.9" equipped="0">
        <minTTC time="94.10" position="10.64,8.00" value="2.47" speed="6.37" />
        <maxDRAC time="94.10" position="10.64,8.00" value="1.29" speed="6.37" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="95.09" position="9.44,7.64" value="11.51" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="87.70" end="120.00" ego="car_NW.1" foe="walk_NS.11" equipped="0">
        <minTTC time="114.30" position="-7.85,10.73" value="2.34" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="114.60" position="-7.59,10.31" value="1.64" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="88.60" end="120.00" ego="car_NW.1" foe="walk_WN.17" equipped="0">
        <minTTC time="108.50" position="-6.88,8.00" value="0.23" speed="0.00" />
        <maxDRAC time="95.40" position="-10.42,-7.19" value="0.74" speed="4.67" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="109.40" position="-6.87,8.00" value="0.30" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="90.80" end="120.00" ego="car_NS.2" foe="walk_WN.11" equipped="0">
        <minTTC time="106.90" position="-7.08,9.11" value="2.92" speed="0.00" />
        <maxDRAC time="102.90" position="-8.62,3.97" value="0.00" speed="0.00" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="109.60" position="-7.36,13.04" value="1.57" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="90.90" end="98.00" ego="car_SE.1" foe="walk_EW.10" equipped="0">
        <minTTC time="94.50" position="15.00,7.87" value="2.12" speed="6.41" />
        <maxDRAC time="94.50" position="15.00,7.87" value="1.51" speed="6.41" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="95.56" position="13.52,7.36" value="11.17" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="91.10" end="120.00" ego="car_NE.1" foe="walk_ES.11" equipped="0">
        <minTTC time="112.10" position="8.64,-1.65" value="1.66" speed="3.32" />
        <maxDRAC time="112.10" position="8.64,-1.65" value="1.00" speed="3.32" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="112.70" position="8.64,-2.48" value="3.44" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="91.20" end="120.00" ego="car_NW.1" foe="walk_WN.8" equipped="0">
        <minTTC time="110.80" position="-6.77,7.26" value="0.00" speed="0.00" />
        <maxDRAC time="95.80" position="-13.86,-8.00" value="0.35" speed="3.29" />
        <PET time="110.80" position="-6.77,7.26" value="0.00" />
        <minDistance time="111.20" position="-6.38,7.66" value="-0.27" />
        <contact time="110.80" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="91.50" end="120.00" ego="car_NE.1" foe="walk_ES.8" equipped="0">
        <minTTC time="112.10" position="8.64,-0.54" value="1.40" speed="3.32" />
        <maxDRAC time="112.10" position="8.64,-0.54" value="1.19" speed="3.32" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="112.71" position="8.64,-1.39" value="2.92" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="91.70" end="120.00" ego="car_NW.1" foe="walk_WN.12" equipped="0">
        <minTTC time="111.20" position="-7.89,4.70" value="2.64" speed="0.00" />
        <maxDRAC time="95.90" position="-15.17,-8.00" value="0.26" speed="2.84" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="114.70" position="-7.07,9.14" value="0.81" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="92.00" end="98.20" ego="car_SE.1" foe="walk_EN.10" equipped="0">
        <minTTC time="94.50" position="18.36,8.00" value="2.47" speed="6.41" />
        <maxDRAC time="94.50" position="18.36,8.00" value="1.30" speed="6.41" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="96.00" position="16.27,8.00" value="11.81" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="92.20" end="98.30" ego="car_SE.1" foe="walk_ES.15" equipped="0">
        <minTTC time="94.60" position="19.08,8.00" value="2.45" speed="6.41" />
        <maxDRAC time="94.60" position="19.08,8.00" value="1.31" speed="6.41" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="96.10" position="17.00,8.00" value="11.81" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="92.70" end="98.40" ego="car_SE.1" foe="walk_EW.9" equipped="0">
        <minTTC time="94.60" position="21.60,8.00" value="2.65" speed="6.41" />
        <maxDRAC time="94.60" position="21.60,8.00" value="1.21" speed="6.41" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="96.30" position="19.23,8.00" value="11.81" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="92.80" end="120.00" ego="car_NW.1" foe="walk_WN.15" equipped="0">
        <minTTC time="115.70" position="-6.71,7.32" value="0.00" speed="0.00" />
        <maxDRAC time="96.00" position="-18.52,-8.00" value="0.18" speed="2.39" />
        <PET time="115.70" position="-6.71,7.32" value="0.00" />
        <minDistance time="115.90" position="-6.53,7.50" value="-0.16" />
        <contact time="115.64" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="93.10" end="98.60" ego="car_SE.1" foe="walk_ES.11" equipped="0">
        <minTTC time="94.70" position="23.40,8.00" value="2.73" speed="6.41" />
        <maxDRAC time="94.70" position="23.40,8.00" value="1.18" speed="6.41" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="96.50" position="20.90,8.00" value="11.81" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="93.20" end="98.70" ego="car_SE.1" foe="walk_EN.4" equipped="0">
        <minTTC time="94.70" position="24.65,7.36" value="2.78" speed="6.41" />
        <maxDRAC time="94.70" position="24.65,7.36" value="1.15" speed="6.41" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="96.60" position="22.01,7.36" value="11.17" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="93.20" end="98.60" ego="car_SE.1" foe="walk_ES.8" equipped="0">
        <minTTC time="94.70" position="24.26,8.00" value="2.81" speed="6.41" />
        <maxDRAC time="94.70" position="24.26,8.00" value="1.14" speed="6.41" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="96.60" position="21.62,8.00" value="11.81" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="93.70" end="100.70" ego="car_SN.2" foe="walk_EN.9" equipped="0">
        <minTTC time="97.00" position="7.57,9.50" value="1.82" speed="8.78" />
        <maxDRAC time="96.20" position="8.36,8.72" value="1.34" speed="7.17" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="98.30" position="8.00,11.14" value="2.21" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="94.10" end="120.00" ego="car_SE.2" foe="walk_ES.1" equipped="0">
        <minTTC time="101.70" position="6.81,-7.07" value="0.00" speed="0.00" />
        <maxDRAC time="99.00" position="7.57,-4.77" value="0.60" speed="1.06" />
        <PET time="101.70" position="6.81,-7.07" value="0.00" />
        <minDistance time="103.10" position="6.40,-7.36" value="-0.33" />
        <contact time="101.66" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="94.20" end="120.00" ego="car_SE.2" foe="walk_ES.10" equipped="0">
        <minTTC time="101.50" position="6.87,-6.75" value="0.00" speed="0.00" />
        <maxDRAC time="100.20" position="7.35,-5.25" value="0.00" speed="0.00" />
        <PET time="103.70" position="6.42,-8.28" value="0.00" />
        <minDistance time="104.20" position="5.75,-9.54" value="-0.34" />
        <contact time="103.61" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="94.20" end="120.00" ego="car_SE.2" foe="walk_ES.9" equipped="0">
        <minTTC time="106.30" position="7.44,-8.44" value="1.29" speed="0.00" />
        <maxDRAC time="98.90" position="8.64,0.26" value="0.15" speed="1.51" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="106.90" position="7.05,-9.17" value="0.81" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="94.70" end="120.00" ego="car_NE.1" foe="walk_SW.11" equipped="0">
        <minTTC time="112.20" position="8.00,-4.18" value="1.25" speed="3.03" />
        <maxDRAC time="112.10" position="8.00,-4.32" value="1.32" speed="3.32" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="115.04" position="8.00,-0.23" value="2.00" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="94.90" end="120.00" ego="car_NS.2" foe="walk_WN.10" equipped="0">
        <minTTC time="110.50" position="-7.05,9.18" value="2.86" speed="0.00" />
        <maxDRAC time="109.00" position="-8.00,7.33" value="0.00" speed="0.00" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="113.10" position="-7.36,12.98" value="1.57" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="95.10" end="120.00" ego="car_NE.1" foe="walk_ES.19" equipped="0">
        <minTTC time="112.50" position="8.64,0.93" value="1.97" speed="1.68" />
        <maxDRAC time="112.50" position="8.64,0.93" value="0.43" speed="1.68" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="113.34" position="8.64,-0.23" value="2.64" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="95.40" end="120.00" ego="car_NS.2" foe="walk_WN.12" equipped="0">
        <minTTC time="114.70" position="-7.07,9.14" value="2.89" speed="0.00" />
        <maxDRAC time="111.10" position="-7.94,4.56" value="0.00" speed="0.00" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="117.40" position="-7.36,13.08" value="1.57" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="96.30" end="120.00" ego="car_SE.2" foe="walk_EW.10" equipped="0">
        <minTTC time="98.00" position="10.13,7.00" value="3.00" speed="5.56" />
        <maxDRAC time="98.00" position="10.13,7.00" value="0.93" speed="5.56" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="99.20" position="8.38,7.46" value="14.04" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="96.50" end="120.00" ego="car_NW.1" foe="walk_NW.10" equipped="0">
        <minTTC time="114.70" position="-7.91,11.25" value="2.58" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="116.10" position="-7.60,9.48" value="1.42" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="96.60" end="120.00" ego="car_SE.2" foe="walk_ES.15" equipped="0">
        <minTTC time="117.90" position="6.74,-6.97" value="0.00" speed="0.00" />
        <maxDRAC time="98.50" position="13.66,8.00" value="0.35" speed="3.31" />
        <PET time="117.90" position="6.74,-6.97" value="0.00" />
        <minDistance time="118.10" position="6.46,-6.86" value="-0.27" />
        <contact time="117.82" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="96.90" end="120.00" ego="car_SE.2" foe="walk_ES.11" equipped="0">
        <minTTC time="117.80" position="7.31,-9.21" value="1.42" speed="0.00" />
        <maxDRAC time="98.70" position="17.84,8.00" value="0.19" speed="2.41" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="118.20" position="7.02,-9.83" value="0.97" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="97.00" end="120.00" ego="car_SE.2" foe="walk_ES.8" equipped="0">
        <minTTC time="117.90" position="7.03,-7.85" value="0.38" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="118.10" position="6.86,-7.84" value="0.25" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="97.10" end="120.00" ego="car_NW.1" foe="walk_NW.19" equipped="0">
        <minTTC time="115.90" position="-7.98,10.43" value="2.38" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="116.70" position="-7.59,9.49" value="1.41" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="97.20" end="120.00" ego="car_SE.2" foe="walk_ES.19" equipped="0">
        <minTTC time="119.30" position="7.57,-8.28" value="1.58" speed="0.00" />
        <maxDRAC time="98.80" position="20.72,8.00" value="0.12" speed="1.96" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="7.21,-8.09" value="0.65" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="97.60" end="120.00" ego="car_NE.1" foe="walk_SE.15" equipped="0">
        <minTTC time="112.10" position="8.43,-8.65" value="2.61" speed="3.32" />
        <maxDRAC time="112.10" position="8.43,-8.65" value="0.64" speed="3.32" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="113.20" position="9.34,-7.64" value="7.24" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="97.70" end="120.00" ego="car_NW.1" foe="walk_NW.16" equipped="0">
        <minTTC time="116.50" position="-7.81,10.45" value="2.20" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="117.30" position="-7.57,9.51" value="1.40" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="98.30" end="120.00" ego="car_NE.1" foe="walk_SE.9" equipped="0">
        <minTTC time="112.00" position="7.25,-8.93" value="2.79" speed="3.12" />
        <maxDRAC time="111.90" position="7.15,-9.02" value="0.50" speed="2.93" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="113.80" position="9.02,-7.16" value="6.66" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="98.50" end="120.00" ego="car_NW.1" foe="walk_NE.10" equipped="0">
        <minTTC time="117.20" position="-7.63,10.49" value="2.02" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="117.30" position="-7.25,10.35" value="1.33" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="99.50" end="120.00" ego="car_NW.1" foe="walk_NW.8" equipped="0">
        <minTTC time="118.70" position="-7.43,9.87" value="1.59" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="118.80" position="-7.43,9.73" value="1.33" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="100.10" end="120.00" ego="car_NE.1" foe="walk_ES.20" equipped="0">
        <minTTC time="111.90" position="7.36,-1.80" value="1.86" speed="2.93" />
        <maxDRAC time="111.90" position="7.36,-1.80" value="0.79" speed="2.93" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="112.70" position="7.36,-2.91" value="2.54" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="100.10" end="120.00" ego="car_SE.2" foe="walk_ES.20" equipped="0">
        <minTTC time="117.20" position="6.88,-8.00" value="0.23" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="117.30" position="6.87,-8.00" value="0.30" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="100.90" end="120.00" ego="car_NW.1" foe="walk_NW.6" equipped="0">
        <minTTC time="118.80" position="-7.73,11.65" value="2.51" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="-7.64,9.98" value="1.60" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="101.50" end="120.00" ego="car_NW.1" foe="walk_NW.17" equipped="0">
        <minTTC time="120.00" position="-7.84,10.85" value="2.37" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="-7.84,10.85" value="2.04" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="110.10" end="120.00" ego="car_SE.2" foe="walk_SW.22" equipped="0">
        <minTTC time="119.60" position="6.67,-8.61" value="0.25" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="119.60" position="6.67,-8.61" value="0.28" />
        <brakeActivations value="0" times="" />
    </conflict>
</SSMLog>
