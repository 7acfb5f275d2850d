<?xml version="1.0" encoding="UTF-8"?>
<SSMLog>
    <conflict begin="54145.50" end="54209.80" ego="1695567745137750" foe="1695569525266753.0" equipped="1">
        <minTTC time="54146.80" position="298.08,182.56" value="1.68" speed="10.83" />
        <maxDRAC time="54145.90" position="298.54,181.05" value="3.41" speed="13.79" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54204.80" position="272.82,198.04" value="8.50" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54146.20" end="54160.40" ego="1695567743487001" foe="1695568738601786.0" equipped="0">
        <minTTC time="54151.00" position="267.32,249.49" value="2.51" speed="2.08" />
        <maxDRAC time="54151.10" position="267.21,249.46" value="0.27" speed="1.63" />
        <PET time="54156.90" position="263.69,248.32" value="2.50" />
        <minDistance time="54156.80" position="261.13,247.49" value="2.64" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54147.20" end="54213.00" ego="1695567746790102" foe="1695569525266753.0" equipped="0">
        <minTTC time="54148.20" position="297.38,184.92" value="1.44" speed="13.88" />
        <maxDRAC time="54148.20" position="297.38,184.92" value="4.83" speed="13.88" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54157.40" position="292.17,200.21" value="2.94" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54156.00" end="54170.60" ego="1695567673539933" foe="1695568738601786.1" equipped="0">
        <minTTC time="54165.40" position="271.43,251.35" value="2.65" speed="6.62" />
        <maxDRAC time="54165.40" position="271.43,251.35" value="1.25" speed="6.62" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54168.20" position="271.43,251.35" value="6.14" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54165.60" end="54173.20" ego="1695567723937503" foe="1695568738601786.1" equipped="1">
        <minTTC time="54167.60" position="271.43,251.35" value="2.59" speed="6.71" />
        <maxDRAC time="54167.60" position="271.43,251.35" value="1.30" speed="6.71" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54170.60" position="271.43,251.35" value="6.14" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54190.90" end="54199.60" ego="1695567755166847" foe="1695569525266753.0" equipped="1">
        <minTTC time="54191.50" position="272.82,198.04" value="1.69" speed="12.65" />
        <maxDRAC time="54191.50" position="272.82,198.04" value="3.74" speed="12.65" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54196.10" position="272.82,198.04" value="0.65" />
        <brakeActivations value="1" times="54192.42" />
    </conflict>
    <conflict begin="54192.70" end="54201.40" ego="1695567783364856" foe="1695569525266753.0" equipped="0">
        <minTTC time="54193.30" position="272.83,198.02" value="1.99" speed="10.82" />
        <maxDRAC time="54193.30" position="272.83,198.02" value="2.72" speed="10.82" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54198.60" position="272.82,198.04" value="0.66" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54198.10" end="54216.30" ego="1695567797568421" foe="1695569525266753.3" equipped="1">
        <minTTC time="54198.30" position="294.60,193.44" value="2.18" speed="13.89" />
        <maxDRAC time="54198.30" position="294.60,193.44" value="3.18" speed="13.89" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54202.50" position="292.11,200.38" value="5.82" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54200.00" end="54217.70" ego="1695567799666351" foe="1695569525266753.4" equipped="0">
        <minTTC time="54200.00" position="301.52,171.13" value="0.94" speed="12.71" />
        <maxDRAC time="54200.00" position="301.52,171.13" value="6.73" speed="12.71" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54201.04" position="301.00,172.87" value="2.98" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54214.70" end="54222.20" ego="1695567734140662" foe="1695569525266753.0" equipped="1">
        <minTTC time="54218.00" position="272.82,198.04" value="1.43" speed="7.02" />
        <maxDRAC time="54218.00" position="272.82,198.04" value="2.46" speed="7.02" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54219.60" position="272.82,198.04" value="4.16" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54215.00" end="54223.10" ego="1695567740239157" foe="1695569525266753.0" equipped="0">
        <minTTC time="54219.30" position="272.82,198.04" value="0.58" speed="6.79" />
        <maxDRAC time="54219.30" position="272.82,198.04" value="5.89" speed="6.79" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54220.50" position="272.82,198.04" value="0.70" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54216.00" end="54222.80" ego="1695567816964576" foe="1695569525266753.5" equipped="0">
        <minTTC time="54217.90" position="300.06,176.00" value="0.57" speed="13.89" />
        <maxDRAC time="54217.90" position="300.06,176.00" value="12.21" speed="13.89" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54218.39" position="299.81,176.83" value="2.99" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54217.30" end="54224.60" ego="1695567740788824" foe="1695569525266753.0" equipped="0">
        <minTTC time="54220.40" position="272.82,198.04" value="1.42" speed="6.79" />
        <maxDRAC time="54220.40" position="272.82,198.04" value="2.38" speed="6.79" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54222.00" position="272.82,198.04" value="4.15" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54217.50" end="54224.70" ego="1695567768563931" foe="1695569525266753.0" equipped="1">
        <minTTC time="54221.50" position="272.82,198.04" value="0.51" speed="7.48" />
        <maxDRAC time="54221.50" position="272.82,198.04" value="7.31" speed="7.48" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54222.50" position="272.82,198.04" value="0.70" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54218.20" end="54227.80" ego="1695567814865479" foe="1695569525266753.5" equipped="0">
        <minTTC time="54220.20" position="298.89,179.87" value="0.79" speed="12.65" />
        <maxDRAC time="54220.20" position="298.89,179.87" value="8.05" speed="12.65" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54221.57" position="298.20,182.18" value="2.99" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54219.90" end="54227.70" ego="1695567808713489" foe="1695569525266753.0" equipped="0">
        <minTTC time="54224.10" position="272.82,198.04" value="0.37" speed="6.80" />
        <maxDRAC time="54224.10" position="272.82,198.04" value="9.21" speed="6.80" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54225.30" position="272.82,198.04" value="0.53" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54220.40" end="54228.10" ego="1695567766014506" foe="1695569525266753.0" equipped="0">
        <minTTC time="54223.60" position="272.82,198.04" value="1.35" speed="6.79" />
        <maxDRAC time="54223.60" position="272.82,198.04" value="2.51" speed="6.79" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54225.10" position="272.82,198.04" value="3.85" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54220.40" end="54231.00" ego="1695567819763981" foe="1695569525266753.5" equipped="0">
        <minTTC time="54222.20" position="297.88,183.24" value="1.23" speed="10.93" />
        <maxDRAC time="54222.20" position="297.88,183.24" value="4.46" speed="10.93" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54224.20" position="296.85,186.60" value="2.99" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54220.50" end="54229.20" ego="1695567814865479" foe="1695569525266753.4" equipped="0">
        <minTTC time="54221.30" position="292.83,204.60" value="2.57" speed="10.22" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54224.30" position="292.71,204.66" value="3.72" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54222.40" end="54230.20" ego="1695567815663813" foe="1695569525266753.0" equipped="0">
        <minTTC time="54226.50" position="272.82,198.04" value="0.50" speed="6.79" />
        <maxDRAC time="54226.50" position="272.82,198.04" value="6.73" speed="6.79" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54227.70" position="272.82,198.04" value="0.72" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54223.40" end="54230.40" ego="1695567819312302" foe="1695569525266753.0" equipped="0">
        <minTTC time="54226.30" position="272.82,198.04" value="1.37" speed="7.14" />
        <maxDRAC time="54226.30" position="272.82,198.04" value="2.61" speed="7.14" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54227.80" position="272.82,198.04" value="4.14" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54224.90" end="54233.00" ego="1695567809612117" foe="1695569525266753.0" equipped="0">
        <minTTC time="54229.10" position="272.82,198.04" value="0.35" speed="6.79" />
        <maxDRAC time="54229.10" position="272.82,198.04" value="9.64" speed="6.79" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54230.40" position="272.82,198.04" value="0.41" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54226.10" end="54240.00" ego="1695567825462201" foe="1695569525266753.5" equipped="1">
        <minTTC time="54226.60" position="295.53,190.60" value="1.83" speed="13.89" />
        <maxDRAC time="54226.60" position="295.53,190.60" value="3.79" speed="13.89" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54240.00" position="285.73,201.97" value="7.58" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54227.00" end="54233.10" ego="1695567820764770" foe="1695569525266753.0" equipped="0">
        <minTTC time="54229.50" position="272.82,198.04" value="1.17" speed="8.28" />
        <maxDRAC time="54229.50" position="272.82,198.04" value="3.54" speed="8.28" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54230.80" position="272.82,198.04" value="4.15" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54229.00" end="54240.00" ego="1695567828364385" foe="1695569525266753.5" equipped="0">
        <minTTC time="54229.30" position="294.06,195.10" value="2.52" speed="12.03" />
        <maxDRAC time="54229.00" position="294.22,194.60" value="2.48" speed="12.92" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54240.00" position="285.73,201.97" value="10.15" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54230.00" end="54240.00" ego="1695567829360747" foe="1695569525266753.5" equipped="0">
        <minTTC time="54230.40" position="293.45,196.94" value="1.94" speed="14.23" />
        <maxDRAC time="54230.40" position="293.45,196.94" value="3.66" speed="14.23" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54238.50" position="288.23,202.75" value="4.38" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54230.50" end="54240.00" ego="1695567829360747" foe="1695569525266753.2" equipped="0">
        <minTTC time="54232.50" position="288.85,202.36" value="1.31" speed="6.09" />
        <maxDRAC time="54230.70" position="291.85,203.30" value="3.83" speed="14.19" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54233.89" position="286.52,201.64" value="3.86" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54230.50" end="54240.00" ego="1695567829360747" foe="1695569525266753.3" equipped="0">
        <minTTC time="54232.60" position="288.85,201.79" value="1.21" speed="5.64" />
        <maxDRAC time="54230.70" position="292.01,202.77" value="3.91" speed="14.19" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54233.88" position="286.71,201.12" value="3.31" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54230.60" end="54240.00" ego="1695567829360747" foe="1695569525266753.1" equipped="0">
        <minTTC time="54232.40" position="288.85,202.94" value="1.40" speed="6.54" />
        <maxDRAC time="54230.70" position="291.69,203.82" value="3.75" speed="14.19" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54233.90" position="286.35,202.17" value="4.41" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54230.60" end="54240.00" ego="1695567829360747" foe="1695569525266753.4" equipped="0">
        <minTTC time="54232.40" position="288.69,203.47" value="1.49" speed="6.54" />
        <maxDRAC time="54230.70" position="291.52,204.35" value="3.68" speed="14.19" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54233.90" position="286.19,202.69" value="4.96" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54233.90" end="54240.00" ego="1695567829463229" foe="1695569525266753.1" equipped="1">
        <minTTC time="54235.20" position="284.18,201.49" value="2.48" speed="6.44" />
        <maxDRAC time="54235.30" position="284.02,201.44" value="1.13" speed="5.87" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54237.80" position="279.85,200.15" value="11.87" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54233.90" end="54240.00" ego="1695567829463229" foe="1695569525266753.2" equipped="1">
        <minTTC time="54235.20" position="284.35,200.97" value="2.48" speed="6.44" />
        <maxDRAC time="54235.30" position="284.18,200.92" value="1.17" speed="5.87" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54237.80" position="280.01,199.62" value="11.32" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54233.90" end="54240.00" ego="1695567829463229" foe="1695569525266753.3" equipped="1">
        <minTTC time="54235.30" position="284.34,200.39" value="2.40" speed="5.87" />
        <maxDRAC time="54235.30" position="284.34,200.39" value="1.22" speed="5.87" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54237.80" position="280.17,199.09" value="10.77" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54234.00" end="54240.00" ego="1695567829463229" foe="1695569525266753.4" equipped="1">
        <minTTC time="54235.20" position="284.02,202.02" value="2.54" speed="6.44" />
        <maxDRAC time="54235.20" position="284.02,202.02" value="1.27" speed="6.44" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54237.80" position="279.68,200.67" value="12.42" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54235.90" end="54240.00" ego="1695567833262247" foe="1695569525266753.6" equipped="1">
        <minTTC time="54237.40" position="297.78,183.57" value="1.01" speed="13.52" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54238.50" position="297.22,185.42" value="2.99" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54237.90" end="54240.00" ego="1695567837264401" foe="1695569525266753.6" equipped="0">
        <minTTC time="54239.40" position="296.74,186.93" value="1.85" speed="9.58" />
        <maxDRAC time="54238.90" position="297.01,186.09" value="2.87" speed="11.24" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54240.00" position="296.41,187.93" value="10.03" />
        <brakeActivations value="0" times="" />
    </conflict>
</SSMLog>
