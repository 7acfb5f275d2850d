<?xml version="1.0" encoding="UTF-8"?>
<SSMLog>
    <conflict begin="54145.60" end="54209.70" ego="1695567745137750" foe="1695569525266753.0" equipped="1">
        <minTTC time="54146.90" position="298.03,182.73" value="1.70" speed="10.81" />
        <maxDRAC time="54146.00" position="298.49,181.22" value="3.39" speed="13.78" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54204.80" position="272.82,198.04" value="8.48" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54147.20" end="54213.00" ego="1695567746790102" foe="1695569525266753.0" equipped="1">
        <minTTC time="54148.20" position="297.38,184.92" value="1.43" speed="13.88" />
        <maxDRAC time="54148.20" position="297.38,184.92" value="4.85" speed="13.88" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54157.40" position="292.17,200.21" value="2.94" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54156.00" end="54170.60" ego="1695567673539933" foe="1695568738601786.1" equipped="1">
        <minTTC time="54165.40" position="271.43,251.35" value="2.67" speed="6.59" />
        <maxDRAC time="54165.40" position="271.43,251.35" value="1.24" speed="6.59" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54168.10" position="271.43,251.35" value="6.14" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54165.60" end="54173.20" ego="1695567723937503" foe="1695568738601786.1" equipped="1">
        <minTTC time="54167.60" position="271.43,251.35" value="2.60" speed="6.70" />
        <maxDRAC time="54167.60" position="271.43,251.35" value="1.29" speed="6.70" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54170.60" position="271.43,251.35" value="6.14" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54190.90" end="54199.70" ego="1695567755166847" foe="1695569525266753.0" equipped="1">
        <minTTC time="54191.50" position="272.83,198.01" value="1.96" speed="11.09" />
        <maxDRAC time="54191.50" position="272.83,198.01" value="2.84" speed="11.09" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54196.90" position="272.82,198.04" value="0.65" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54192.70" end="54201.40" ego="1695567783364856" foe="1695569525266753.0" equipped="1">
        <minTTC time="54193.60" position="272.82,198.04" value="2.96" speed="7.31" />
        <maxDRAC time="54193.60" position="272.82,198.04" value="1.24" speed="7.31" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54199.00" position="272.82,198.04" value="0.64" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54198.10" end="54216.30" ego="1695567797568421" foe="1695569525266753.3" equipped="1">
        <minTTC time="54198.30" position="294.60,193.44" value="2.18" speed="13.88" />
        <maxDRAC time="54198.30" position="294.60,193.44" value="3.18" speed="13.88" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54202.50" position="292.11,200.38" value="5.82" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54200.00" end="54217.60" ego="1695567799666351" foe="1695569525266753.4" equipped="1">
        <minTTC time="54200.00" position="301.52,171.13" value="1.09" speed="13.60" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54200.86" position="301.09,172.58" value="2.98" />
        <brakeActivations value="1" times="54200.41" />
    </conflict>
    <conflict begin="54200.50" end="54217.90" ego="1695567799666351" foe="1695569525266753.3" equipped="1">
        <minTTC time="54201.00" position="293.13,197.94" value="2.66" speed="11.06" />
        <maxDRAC time="54201.00" position="293.13,197.94" value="2.08" speed="11.06" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54212.90" position="293.20,203.09" value="3.94" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54214.70" end="54222.20" ego="1695567734140662" foe="1695569525266753.0" equipped="1">
        <minTTC time="54218.00" position="272.82,198.04" value="1.42" speed="7.02" />
        <maxDRAC time="54218.00" position="272.82,198.04" value="2.47" speed="7.02" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54219.60" position="272.82,198.04" value="4.16" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54215.00" end="54223.10" ego="1695567740239157" foe="1695569525266753.0" equipped="1">
        <minTTC time="54219.30" position="272.82,198.04" value="0.57" speed="6.80" />
        <maxDRAC time="54219.30" position="272.82,198.04" value="5.96" speed="6.80" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54220.50" position="272.82,198.04" value="0.70" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54216.00" end="54229.30" ego="1695567816964576" foe="1695569525266753.5" equipped="1">
        <minTTC time="54217.90" position="300.06,176.00" value="0.58" speed="13.78" />
        <maxDRAC time="54217.90" position="300.06,176.00" value="11.96" speed="13.78" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54222.27" position="297.85,183.36" value="2.99" />
        <brakeActivations value="1" times="54217.68" />
    </conflict>
    <conflict begin="54217.30" end="54224.60" ego="1695567740788824" foe="1695569525266753.0" equipped="1">
        <minTTC time="54220.30" position="272.82,198.04" value="1.47" speed="6.79" />
        <maxDRAC time="54220.30" position="272.82,198.04" value="2.31" speed="6.79" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54221.90" position="272.82,198.04" value="4.13" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54217.50" end="54224.70" ego="1695567768563931" foe="1695569525266753.0" equipped="1">
        <minTTC time="54221.50" position="272.82,198.04" value="0.51" speed="7.51" />
        <maxDRAC time="54221.50" position="272.82,198.04" value="7.38" speed="7.51" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54222.50" position="272.82,198.04" value="0.70" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54218.20" end="54230.70" ego="1695567814865479" foe="1695569525266753.5" equipped="1">
        <minTTC time="54220.10" position="298.94,179.70" value="1.74" speed="8.51" />
        <maxDRAC time="54219.50" position="299.25,178.69" value="3.19" speed="11.14" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54223.00" position="297.48,184.58" value="5.88" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54219.90" end="54227.70" ego="1695567808713489" foe="1695569525266753.0" equipped="0">
        <minTTC time="54224.10" position="272.82,198.04" value="0.38" speed="6.79" />
        <maxDRAC time="54224.10" position="272.82,198.04" value="9.00" speed="6.79" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54225.36" position="272.82,198.04" value="0.54" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54220.50" end="54228.20" ego="1695567766014506" foe="1695569525266753.0" equipped="0">
        <minTTC time="54223.70" position="272.82,198.04" value="1.26" speed="6.80" />
        <maxDRAC time="54223.70" position="272.82,198.04" value="2.69" speed="6.80" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54225.10" position="272.82,198.04" value="3.86" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54220.50" end="54240.00" ego="1695567819763981" foe="1695569525266753.5" equipped="1">
        <minTTC time="54222.60" position="297.68,183.91" value="1.65" speed="9.04" />
        <maxDRAC time="54222.60" position="297.68,183.91" value="2.73" speed="9.04" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54232.40" position="292.17,200.21" value="2.90" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54222.30" end="54230.10" ego="1695567815663813" foe="1695569525266753.0" equipped="1">
        <minTTC time="54226.40" position="272.82,198.04" value="0.53" speed="6.79" />
        <maxDRAC time="54226.40" position="272.82,198.04" value="6.46" speed="6.79" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54227.60" position="272.82,198.04" value="0.71" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54223.10" end="54230.20" ego="1695567819312302" foe="1695569525266753.0" equipped="1">
        <minTTC time="54226.00" position="272.82,198.04" value="1.43" speed="6.99" />
        <maxDRAC time="54226.00" position="272.82,198.04" value="2.44" speed="6.99" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54227.60" position="272.82,198.04" value="4.17" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54224.80" end="54232.90" ego="1695567809612117" foe="1695569525266753.0" equipped="0">
        <minTTC time="54229.00" position="272.82,198.04" value="0.35" speed="6.80" />
        <maxDRAC time="54229.00" position="272.82,198.04" value="9.81" speed="6.80" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54230.30" position="272.82,198.04" value="0.41" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54226.10" end="54240.00" ego="1695567825462201" foe="1695569525266753.5" equipped="1">
        <minTTC time="54226.60" position="295.53,190.60" value="1.84" speed="13.88" />
        <maxDRAC time="54226.60" position="295.53,190.60" value="3.78" speed="13.88" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54240.00" position="285.73,201.97" value="7.58" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54230.50" end="54240.00" ego="1695567829360747" foe="1695569525266753.3" equipped="1">
        <minTTC time="54230.50" position="292.35,202.88" value="2.19" speed="13.18" />
        <maxDRAC time="54230.50" position="292.35,202.88" value="3.01" speed="13.18" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54236.60" position="282.18,199.72" value="3.85" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54230.60" end="54240.00" ego="1695567829360747" foe="1695569525266753.1" equipped="1">
        <minTTC time="54230.60" position="291.85,203.87" value="2.28" speed="12.58" />
        <maxDRAC time="54230.60" position="291.85,203.87" value="2.76" speed="12.58" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54236.60" position="281.85,200.77" value="4.84" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54230.60" end="54240.00" ego="1695567829360747" foe="1695569525266753.2" equipped="1">
        <minTTC time="54230.60" position="292.02,203.35" value="2.24" speed="12.58" />
        <maxDRAC time="54230.60" position="292.02,203.35" value="2.81" speed="12.58" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54236.60" position="282.01,200.24" value="4.34" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54230.60" end="54240.00" ego="1695567829360747" foe="1695569525266753.4" equipped="1">
        <minTTC time="54230.60" position="291.69,204.40" value="2.32" speed="12.58" />
        <maxDRAC time="54230.60" position="291.69,204.40" value="2.71" speed="12.58" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54236.60" position="281.69,201.29" value="5.35" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54233.90" end="54240.00" ego="1695567829463229" foe="1695569525266753.1" equipped="1">
        <minTTC time="54235.20" position="284.18,201.49" value="2.48" speed="6.43" />
        <maxDRAC time="54235.30" position="284.02,201.44" value="1.13" speed="5.86" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54237.80" position="279.85,200.15" value="11.87" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54233.90" end="54240.00" ego="1695567829463229" foe="1695569525266753.2" equipped="1">
        <minTTC time="54235.20" position="284.35,200.97" value="2.48" speed="6.43" />
        <maxDRAC time="54235.30" position="284.18,200.92" value="1.17" speed="5.86" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54237.80" position="280.01,199.62" value="11.32" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54233.90" end="54240.00" ego="1695567829463229" foe="1695569525266753.3" equipped="1">
        <minTTC time="54235.30" position="284.34,200.39" value="2.40" speed="5.86" />
        <maxDRAC time="54235.40" position="284.18,200.34" value="1.03" speed="5.28" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54237.80" position="280.17,199.09" value="10.77" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54234.00" end="54240.00" ego="1695567829463229" foe="1695569525266753.4" equipped="1">
        <minTTC time="54235.20" position="284.02,202.02" value="2.54" speed="6.43" />
        <maxDRAC time="54235.20" position="284.02,202.02" value="1.27" speed="6.43" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54237.80" position="279.68,200.67" value="12.42" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54235.90" end="54240.00" ego="1695567833262247" foe="1695569525266753.6" equipped="1">
        <minTTC time="54237.40" position="297.78,183.57" value="0.95" speed="13.52" />
        <maxDRAC time="54237.40" position="297.78,183.57" value="7.15" speed="13.52" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54238.50" position="297.22,185.42" value="2.99" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54237.90" end="54240.00" ego="1695567837264401" foe="1695569525266753.6" equipped="1">
        <minTTC time="54239.30" position="296.79,186.76" value="1.64" speed="10.36" />
        <maxDRAC time="54238.40" position="297.28,185.25" value="3.27" speed="13.12" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54240.00" position="296.41,187.93" value="9.21" />
        <brakeActivations value="0" times="" />
    </conflict>
</SSMLog>
