<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Ieee421Baseline" guid="{17c58a2c-4cc5-5c9c-a7f8-a976ce64c9c0}" description="Conventional baseline (IEEE Std 421.5): ESAC1A exciter and IEEEST stabiliser; inputs and outputs are deviations from the operating point" generationTool="gridfmu 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="Ieee421Baseline" canHandleVariableCommunicationStepSize="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true"/>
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
    <Category name="logStatusWarning" description="Messages of calls that return fmi2Warning"/>
    <Category name="logStatusError" description="Messages of calls that return fmi2Error or fmi2Discard"/>
    <Category name="logStatusFatal" description="Messages of calls that return fmi2Fatal"/>
    <Category name="logAll" description="Everything, including call traces"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="G4.dVt" valueReference="0" description="terminal voltage deviation Vt - Vt0" causality="input" variability="continuous">
      <Real unit="pu" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="G4.dIfd" valueReference="1" description="field current deviation Ifd - Ifd0" causality="input" variability="continuous">
      <Real unit="pu" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="G2.dOmega" valueReference="2" description="speed deviation omega - 1" causality="input" variability="continuous">
      <Real unit="pu" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="G4.dEfd" valueReference="3" description="ESAC1A field voltage deviation Efd - Efd0, Efd = VE*FEX(KC*IFD/VE)" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G2.Vs" valueReference="4" description="IEEEST output, limited to [LSMIN, LSMAX]" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="TR" valueReference="5" description="ESAC1A transducer time constant" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="TC" valueReference="6" description="ESAC1A lead time constant" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="TB" valueReference="7" description="ESAC1A lag time constant" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="KA" valueReference="8" description="ESAC1A regulator gain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="pu" start="400.0"/>
    </ScalarVariable>
    <ScalarVariable name="TA" valueReference="9" description="ESAC1A regulator time constant" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="VAMAX" valueReference="10" description="ESAC1A regulator upper (non-windup) limit" causality="parameter" variability="fixed" initial="exact">
      <Real unit="pu" start="14.5"/>
    </ScalarVariable>
    <ScalarVariable name="VAMIN" valueReference="11" description="ESAC1A regulator lower (non-windup) limit" causality="parameter" variability="fixed" initial="exact">
      <Real unit="pu" start="-14.5"/>
    </ScalarVariable>
    <ScalarVariable name="VRMAX" valueReference="12" description="ESAC1A regulator output upper limit" causality="parameter" variability="fixed" initial="exact">
      <Real unit="pu" start="6.03"/>
    </ScalarVariable>
    <ScalarVariable name="VRMIN" valueReference="13" description="ESAC1A regulator output lower limit" causality="parameter" variability="fixed" initial="exact">
      <Real unit="pu" start="-5.43"/>
    </ScalarVariable>
    <ScalarVariable name="TE" valueReference="14" description="ESAC1A exciter time constant" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.8"/>
    </ScalarVariable>
    <ScalarVariable name="KF" valueReference="15" description="ESAC1A rate-feedback gain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="pu" start="0.03"/>
    </ScalarVariable>
    <ScalarVariable name="TF" valueReference="16" description="ESAC1A rate-feedback time constant" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="KC" valueReference="17" description="ESAC1A rectifier loading factor" causality="parameter" variability="fixed" initial="exact">
      <Real unit="pu" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="KD" valueReference="18" description="ESAC1A demagnetising factor" causality="parameter" variability="fixed" initial="exact">
      <Real unit="pu" start="0.38"/>
    </ScalarVariable>
    <ScalarVariable name="KE" valueReference="19" description="ESAC1A exciter field constant" causality="parameter" variability="fixed" initial="exact">
      <Real unit="pu" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="E1" valueReference="20" description="ESAC1A first saturation point VE1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="pu" start="4.18"/>
    </ScalarVariable>
    <ScalarVariable name="SE1" valueReference="21" description="ESAC1A saturation SE(VE1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="pu" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="E2" valueReference="22" description="ESAC1A second saturation point VE2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="pu" start="3.14"/>
    </ScalarVariable>
    <ScalarVariable name="SE2" valueReference="23" description="ESAC1A saturation SE(VE2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="pu" start="0.03"/>
    </ScalarVariable>
    <ScalarVariable name="A1" valueReference="24" description="IEEEST filter denominator A1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="A2" valueReference="25" description="IEEEST filter denominator A2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="A3" valueReference="26" description="IEEEST filter denominator A3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="A4" valueReference="27" description="IEEEST filter denominator A4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="A5" valueReference="28" description="IEEEST filter numerator A5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="A6" valueReference="29" description="IEEEST filter numerator A6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="T1" valueReference="30" description="IEEEST first lead" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.247"/>
    </ScalarVariable>
    <ScalarVariable name="T2" valueReference="31" description="IEEEST first lag" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0731"/>
    </ScalarVariable>
    <ScalarVariable name="T3" valueReference="32" description="IEEEST second lead" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.247"/>
    </ScalarVariable>
    <ScalarVariable name="T4" valueReference="33" description="IEEEST second lag" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0731"/>
    </ScalarVariable>
    <ScalarVariable name="T5" valueReference="34" description="IEEEST washout numerator" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="T6" valueReference="35" description="IEEEST washout denominator" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="KS" valueReference="36" description="IEEEST gain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="pu" start="6.5"/>
    </ScalarVariable>
    <ScalarVariable name="LSMIN" valueReference="37" description="IEEEST lower output limit" causality="parameter" variability="tunable" initial="exact">
      <Real unit="pu" start="-0.1"/>
    </ScalarVariable>
    <ScalarVariable name="LSMAX" valueReference="38" description="IEEEST upper output limit" causality="parameter" variability="tunable" initial="exact">
      <Real unit="pu" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="Vt0" valueReference="39" description="G4 terminal voltage at the operating point" causality="parameter" variability="fixed" initial="exact">
      <Real unit="pu" start="0.9972"/>
    </ScalarVariable>
    <ScalarVariable name="Ifd0" valueReference="40" description="G4 field current at the operating point" causality="parameter" variability="fixed" initial="exact">
      <Real unit="pu" start="1.6514837186066353"/>
    </ScalarVariable>
    <ScalarVariable name="Efd0" valueReference="41" description="G4 field voltage at the operating point" causality="parameter" variability="fixed" initial="exact">
      <Real unit="pu" start="1.6514837186066353"/>
    </ScalarVariable>
    <ScalarVariable name="integratorStep" valueReference="42" description="internal RK4 substep (s); the last substep lands on the communication point" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" min="0.0" start="0.001"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="4" dependencies="2"/>
      <Unknown index="5" dependencies="3"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="4"/>
      <Unknown index="5"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
