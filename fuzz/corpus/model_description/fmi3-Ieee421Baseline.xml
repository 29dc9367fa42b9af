<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Ieee421Baseline" description="Conventional baseline (IEEE Std 421.5): ESAC1A exciter and IEEEST stabiliser; inputs and outputs are deviations from the operating point" generationTool="gridfmu 0.1.0" instantiationToken="{17c58a2c-4cc5-5c9c-a7f8-a976ce64c9c0}" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="Ieee421Baseline" canHandleVariableCommunicationStepSize="true" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" hasEventMode="false" providesIntermediateUpdate="false" canReturnEarlyAfterIntermediateUpdate="false"/>
  <UnitDefinitions>
    <Unit name="pu">
      <BaseUnit/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="s2">
      <BaseUnit s="2"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Events: discrete changes, disturbances, state restores"/>
    <Category name="logStatusWarning" description="Messages of calls that return fmi3Warning"/>
    <Category name="logStatusError" description="Messages of calls that return fmi3Error or fmi3Discard"/>
    <Category name="logStatusFatal" description="Messages of calls that return fmi3Fatal"/>
    <Category name="logAll" description="Everything, including call traces"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous" description="Simulation time"/>
    <Float64 name="G4.dVt" valueReference="1" description="terminal voltage deviation Vt - Vt0" causality="input" variability="continuous" unit="pu" start="0.0"/>
    <Float64 name="G4.dIfd" valueReference="2" description="field current deviation Ifd - Ifd0" causality="input" variability="continuous" unit="pu" start="0.0"/>
    <Float64 name="G2.dOmega" valueReference="3" description="speed deviation omega - 1" causality="input" variability="continuous" unit="pu" start="0.0"/>
    <Float64 name="G4.dEfd" valueReference="4" description="ESAC1A field voltage deviation Efd - Efd0, Efd = VE*FEX(KC*IFD/VE)" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G2.Vs" valueReference="5" description="IEEEST output, limited to [LSMIN, LSMAX]" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="TR" valueReference="6" description="ESAC1A transducer time constant" causality="parameter" variability="fixed" initial="exact" unit="s" start="0.02"/>
    <Float64 name="TC" valueReference="7" description="ESAC1A lead time constant" causality="parameter" variability="fixed" initial="exact" unit="s" start="0.0"/>
    <Float64 name="TB" valueReference="8" description="ESAC1A lag time constant" causality="parameter" variability="fixed" initial="exact" unit="s" start="0.0"/>
    <Float64 name="KA" valueReference="9" description="ESAC1A regulator gain" causality="parameter" variability="fixed" initial="exact" unit="pu" start="400.0"/>
    <Float64 name="TA" valueReference="10" description="ESAC1A regulator time constant" causality="parameter" variability="fixed" initial="exact" unit="s" start="0.02"/>
    <Float64 name="VAMAX" valueReference="11" description="ESAC1A regulator upper (non-windup) limit" causality="parameter" variability="fixed" initial="exact" unit="pu" start="14.5"/>
    <Float64 name="VAMIN" valueReference="12" description="ESAC1A regulator lower (non-windup) limit" causality="parameter" variability="fixed" initial="exact" unit="pu" start="-14.5"/>
    <Float64 name="VRMAX" valueReference="13" description="ESAC1A regulator output upper limit" causality="parameter" variability="fixed" initial="exact" unit="pu" start="6.03"/>
    <Float64 name="VRMIN" valueReference="14" description="ESAC1A regulator output lower limit" causality="parameter" variability="fixed" initial="exact" unit="pu" start="-5.43"/>
    <Float64 name="TE" valueReference="15" description="ESAC1A exciter time constant" causality="parameter" variability="fixed" initial="exact" unit="s" start="0.8"/>
    <Float64 name="KF" valueReference="16" description="ESAC1A rate-feedback gain" causality="parameter" variability="fixed" initial="exact" unit="pu" start="0.03"/>
    <Float64 name="TF" valueReference="17" description="ESAC1A rate-feedback time constant" causality="parameter" variability="fixed" initial="exact" unit="s" start="1.0"/>
    <Float64 name="KC" valueReference="18" description="ESAC1A rectifier loading factor" causality="parameter" variability="fixed" initial="exact" unit="pu" start="0.2"/>
    <Float64 name="KD" valueReference="19" description="ESAC1A demagnetising factor" causality="parameter" variability="fixed" initial="exact" unit="pu" start="0.38"/>
    <Float64 name="KE" valueReference="20" description="ESAC1A exciter field constant" causality="parameter" variability="fixed" initial="exact" unit="pu" start="1.0"/>
    <Float64 name="E1" valueReference="21" description="ESAC1A first saturation point VE1" causality="parameter" variability="fixed" initial="exact" unit="pu" start="4.18"/>
    <Float64 name="SE1" valueReference="22" description="ESAC1A saturation SE(VE1)" causality="parameter" variability="fixed" initial="exact" unit="pu" start="0.1"/>
    <Float64 name="E2" valueReference="23" description="ESAC1A second saturation point VE2" causality="parameter" variability="fixed" initial="exact" unit="pu" start="3.14"/>
    <Float64 name="SE2" valueReference="24" description="ESAC1A saturation SE(VE2)" causality="parameter" variability="fixed" initial="exact" unit="pu" start="0.03"/>
    <Float64 name="A1" valueReference="25" description="IEEEST filter denominator A1" causality="parameter" variability="fixed" initial="exact" unit="s" start="0.0"/>
    <Float64 name="A2" valueReference="26" description="IEEEST filter denominator A2" causality="parameter" variability="fixed" initial="exact" unit="s2" start="0.0"/>
    <Float64 name="A3" valueReference="27" description="IEEEST filter denominator A3" causality="parameter" variability="fixed" initial="exact" unit="s" start="0.0"/>
    <Float64 name="A4" valueReference="28" description="IEEEST filter denominator A4" causality="parameter" variability="fixed" initial="exact" unit="s2" start="0.0"/>
    <Float64 name="A5" valueReference="29" description="IEEEST filter numerator A5" causality="parameter" variability="fixed" initial="exact" unit="s" start="0.0"/>
    <Float64 name="A6" valueReference="30" description="IEEEST filter numerator A6" causality="parameter" variability="fixed" initial="exact" unit="s2" start="0.0"/>
    <Float64 name="T1" valueReference="31" description="IEEEST first lead" causality="parameter" variability="fixed" initial="exact" unit="s" start="0.247"/>
    <Float64 name="T2" valueReference="32" description="IEEEST first lag" causality="parameter" variability="fixed" initial="exact" unit="s" start="0.0731"/>
    <Float64 name="T3" valueReference="33" description="IEEEST second lead" causality="parameter" variability="fixed" initial="exact" unit="s" start="0.247"/>
    <Float64 name="T4" valueReference="34" description="IEEEST second lag" causality="parameter" variability="fixed" initial="exact" unit="s" start="0.0731"/>
    <Float64 name="T5" valueReference="35" description="IEEEST washout numerator" causality="parameter" variability="fixed" initial="exact" unit="s" start="10.0"/>
    <Float64 name="T6" valueReference="36" description="IEEEST washout denominator" causality="parameter" variability="fixed" initial="exact" unit="s" start="10.0"/>
    <Float64 name="KS" valueReference="37" description="IEEEST gain" causality="parameter" variability="fixed" initial="exact" unit="pu" start="6.5"/>
    <Float64 name="LSMIN" valueReference="38" description="IEEEST lower output limit" causality="parameter" variability="tunable" initial="exact" unit="pu" start="-0.1"/>
    <Float64 name="LSMAX" valueReference="39" description="IEEEST upper output limit" causality="parameter" variability="tunable" initial="exact" unit="pu" start="0.1"/>
    <Float64 name="Vt0" valueReference="40" description="G4 terminal voltage at the operating point" causality="parameter" variability="fixed" initial="exact" unit="pu" start="0.9972"/>
    <Float64 name="Ifd0" valueReference="41" description="G4 field current at the operating point" causality="parameter" variability="fixed" initial="exact" unit="pu" start="1.6514837186066353"/>
    <Float64 name="Efd0" valueReference="42" description="G4 field voltage at the operating point" causality="parameter" variability="fixed" initial="exact" unit="pu" start="1.6514837186066353"/>
    <Float64 name="integratorStep" valueReference="43" description="internal RK4 substep (s); the last substep lands on the communication point" causality="parameter" variability="tunable" initial="exact" unit="s" min="0.0" start="0.001"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="4" dependencies="2"/>
    <Output valueReference="5" dependencies="3"/>
    <InitialUnknown valueReference="4"/>
    <InitialUnknown valueReference="5"/>
  </ModelStructure>
</fmiModelDescription>
