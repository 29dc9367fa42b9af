<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="NewEngland39" guid="{aac51ab2-9a0a-5f7b-8497-c53bcb8886f2}" description="New England 39-bus system with induction-motor loads (reference plant of gridfmu): one-axis generators, static exciters, motors, composite loads, disturbances" generationTool="gridfmu 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="NewEngland39" canHandleVariableCommunicationStepSize="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true"/>
  <UnitDefinitions>
    <Unit name="pu">
      <BaseUnit/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="deg">
      <BaseUnit rad="1" factor="0.017453292519943295"/>
    </Unit>
    <Unit name="MW">
      <BaseUnit kg="1" m="2" s="-3" factor="1000000.0"/>
    </Unit>
    <Unit name="Mvar">
      <BaseUnit kg="1" m="2" s="-3" factor="1000000.0"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Events: discrete changes, disturbances, state restores"/>
    <Category name="logStatusWarning" description="Messages of calls that return fmi2Warning"/>
    <Category name="logStatusError" description="Messages of calls that return fmi2Error or fmi2Discard"/>
    <Category name="logStatusFatal" description="Messages of calls that return fmi2Fatal"/>
    <Category name="logAll" description="Everything, including call traces"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="20.0" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="G1.Vc" valueReference="0" description="supplementary voltage-control signal (mode external_vc)" causality="input" variability="continuous">
      <Real unit="pu" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="G1.Vs" valueReference="1" description="stabiliser signal added at the exciter input (modes avr, external_vc)" causality="input" variability="continuous">
      <Real unit="pu" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="G1.dEfd" valueReference="2" description="field-voltage deviation (mode external_efd)" causality="input" variability="continuous">
      <Real unit="pu" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="G2.Vc" valueReference="3" description="supplementary voltage-control signal (mode external_vc)" causality="input" variability="continuous">
      <Real unit="pu" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="G2.Vs" valueReference="4" description="stabiliser signal added at the exciter input (modes avr, external_vc)" causality="input" variability="continuous">
      <Real unit="pu" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="G2.dEfd" valueReference="5" description="field-voltage deviation (mode external_efd)" causality="input" variability="continuous">
      <Real unit="pu" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="G3.Vc" valueReference="6" description="supplementary voltage-control signal (mode external_vc)" causality="input" variability="continuous">
      <Real unit="pu" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="G3.Vs" valueReference="7" description="stabiliser signal added at the exciter input (modes avr, external_vc)" causality="input" variability="continuous">
      <Real unit="pu" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="G3.dEfd" valueReference="8" description="field-voltage deviation (mode external_efd)" causality="input" variability="continuous">
      <Real unit="pu" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="G4.Vc" valueReference="9" description="supplementary voltage-control signal (mode external_vc)" causality="input" variability="continuous">
      <Real unit="pu" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="G4.Vs" valueReference="10" description="stabiliser signal added at the exciter input (modes avr, external_vc)" causality="input" variability="continuous">
      <Real unit="pu" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="G4.dEfd" valueReference="11" description="field-voltage deviation (mode external_efd)" causality="input" variability="continuous">
      <Real unit="pu" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="G5.Vc" valueReference="12" description="supplementary voltage-control signal (mode external_vc)" causality="input" variability="continuous">
      <Real unit="pu" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="G5.Vs" valueReference="13" description="stabiliser signal added at the exciter input (modes avr, external_vc)" causality="input" variability="continuous">
      <Real unit="pu" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="G5.dEfd" valueReference="14" description="field-voltage deviation (mode external_efd)" causality="input" variability="continuous">
      <Real unit="pu" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="G6.Vc" valueReference="15" description="supplementary voltage-control signal (mode external_vc)" causality="input" variability="continuous">
      <Real unit="pu" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="G6.Vs" valueReference="16" description="stabiliser signal added at the exciter input (modes avr, external_vc)" causality="input" variability="continuous">
      <Real unit="pu" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="G6.dEfd" valueReference="17" description="field-voltage deviation (mode external_efd)" causality="input" variability="continuous">
      <Real unit="pu" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="G7.Vc" valueReference="18" description="supplementary voltage-control signal (mode external_vc)" causality="input" variability="continuous">
      <Real unit="pu" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="G7.Vs" valueReference="19" description="stabiliser signal added at the exciter input (modes avr, external_vc)" causality="input" variability="continuous">
      <Real unit="pu" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="G7.dEfd" valueReference="20" description="field-voltage deviation (mode external_efd)" causality="input" variability="continuous">
      <Real unit="pu" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="G8.Vc" valueReference="21" description="supplementary voltage-control signal (mode external_vc)" causality="input" variability="continuous">
      <Real unit="pu" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="G8.Vs" valueReference="22" description="stabiliser signal added at the exciter input (modes avr, external_vc)" causality="input" variability="continuous">
      <Real unit="pu" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="G8.dEfd" valueReference="23" description="field-voltage deviation (mode external_efd)" causality="input" variability="continuous">
      <Real unit="pu" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="G9.Vc" valueReference="24" description="supplementary voltage-control signal (mode external_vc)" causality="input" variability="continuous">
      <Real unit="pu" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="G9.Vs" valueReference="25" description="stabiliser signal added at the exciter input (modes avr, external_vc)" causality="input" variability="continuous">
      <Real unit="pu" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="G9.dEfd" valueReference="26" description="field-voltage deviation (mode external_efd)" causality="input" variability="continuous">
      <Real unit="pu" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="G10.Vc" valueReference="27" description="supplementary voltage-control signal (mode external_vc)" causality="input" variability="continuous">
      <Real unit="pu" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="G10.Vs" valueReference="28" description="stabiliser signal added at the exciter input (modes avr, external_vc)" causality="input" variability="continuous">
      <Real unit="pu" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="G10.dEfd" valueReference="29" description="field-voltage deviation (mode external_efd)" causality="input" variability="continuous">
      <Real unit="pu" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="G1.delta" valueReference="30" description="rotor angle relative to the centre of inertia" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="G1.omega" valueReference="31" description="rotor speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G1.Vt" valueReference="32" description="terminal voltage magnitude" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G1.Vtr" valueReference="33" description="transducer output (measured terminal voltage)" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G1.Efd" valueReference="34" description="field voltage" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G1.Ifd" valueReference="35" description="field current, E'q + (Xd - X'd) Id" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G1.Eqp" valueReference="36" description="q-axis transient emf E'q" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G1.P" valueReference="37" description="electrical active power" causality="output" variability="continuous" initial="calculated">
      <Real unit="MW"/>
    </ScalarVariable>
    <ScalarVariable name="G1.Q" valueReference="38" description="electrical reactive power" causality="output" variability="continuous" initial="calculated">
      <Real unit="Mvar"/>
    </ScalarVariable>
    <ScalarVariable name="G1.dVtr" valueReference="39" description="Vtr - Vtr0" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G1.dVt" valueReference="40" description="Vt - Vt0" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G1.dOmega" valueReference="41" description="omega - 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G1.dIfd" valueReference="42" description="Ifd - Ifd0" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G2.delta" valueReference="43" description="rotor angle relative to the centre of inertia" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="G2.omega" valueReference="44" description="rotor speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G2.Vt" valueReference="45" description="terminal voltage magnitude" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G2.Vtr" valueReference="46" description="transducer output (measured terminal voltage)" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G2.Efd" valueReference="47" description="field voltage" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G2.Ifd" valueReference="48" description="field current, E'q + (Xd - X'd) Id" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G2.Eqp" valueReference="49" description="q-axis transient emf E'q" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G2.P" valueReference="50" description="electrical active power" causality="output" variability="continuous" initial="calculated">
      <Real unit="MW"/>
    </ScalarVariable>
    <ScalarVariable name="G2.Q" valueReference="51" description="electrical reactive power" causality="output" variability="continuous" initial="calculated">
      <Real unit="Mvar"/>
    </ScalarVariable>
    <ScalarVariable name="G2.dVtr" valueReference="52" description="Vtr - Vtr0" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G2.dVt" valueReference="53" description="Vt - Vt0" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G2.dOmega" valueReference="54" description="omega - 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G2.dIfd" valueReference="55" description="Ifd - Ifd0" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G3.delta" valueReference="56" description="rotor angle relative to the centre of inertia" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="G3.omega" valueReference="57" description="rotor speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G3.Vt" valueReference="58" description="terminal voltage magnitude" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G3.Vtr" valueReference="59" description="transducer output (measured terminal voltage)" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G3.Efd" valueReference="60" description="field voltage" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G3.Ifd" valueReference="61" description="field current, E'q + (Xd - X'd) Id" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G3.Eqp" valueReference="62" description="q-axis transient emf E'q" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G3.P" valueReference="63" description="electrical active power" causality="output" variability="continuous" initial="calculated">
      <Real unit="MW"/>
    </ScalarVariable>
    <ScalarVariable name="G3.Q" valueReference="64" description="electrical reactive power" causality="output" variability="continuous" initial="calculated">
      <Real unit="Mvar"/>
    </ScalarVariable>
    <ScalarVariable name="G3.dVtr" valueReference="65" description="Vtr - Vtr0" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G3.dVt" valueReference="66" description="Vt - Vt0" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G3.dOmega" valueReference="67" description="omega - 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G3.dIfd" valueReference="68" description="Ifd - Ifd0" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G4.delta" valueReference="69" description="rotor angle relative to the centre of inertia" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="G4.omega" valueReference="70" description="rotor speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G4.Vt" valueReference="71" description="terminal voltage magnitude" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G4.Vtr" valueReference="72" description="transducer output (measured terminal voltage)" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G4.Efd" valueReference="73" description="field voltage" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G4.Ifd" valueReference="74" description="field current, E'q + (Xd - X'd) Id" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G4.Eqp" valueReference="75" description="q-axis transient emf E'q" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G4.P" valueReference="76" description="electrical active power" causality="output" variability="continuous" initial="calculated">
      <Real unit="MW"/>
    </ScalarVariable>
    <ScalarVariable name="G4.Q" valueReference="77" description="electrical reactive power" causality="output" variability="continuous" initial="calculated">
      <Real unit="Mvar"/>
    </ScalarVariable>
    <ScalarVariable name="G4.dVtr" valueReference="78" description="Vtr - Vtr0" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G4.dVt" valueReference="79" description="Vt - Vt0" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G4.dOmega" valueReference="80" description="omega - 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G4.dIfd" valueReference="81" description="Ifd - Ifd0" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G5.delta" valueReference="82" description="rotor angle relative to the centre of inertia" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="G5.omega" valueReference="83" description="rotor speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G5.Vt" valueReference="84" description="terminal voltage magnitude" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G5.Vtr" valueReference="85" description="transducer output (measured terminal voltage)" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G5.Efd" valueReference="86" description="field voltage" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G5.Ifd" valueReference="87" description="field current, E'q + (Xd - X'd) Id" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G5.Eqp" valueReference="88" description="q-axis transient emf E'q" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G5.P" valueReference="89" description="electrical active power" causality="output" variability="continuous" initial="calculated">
      <Real unit="MW"/>
    </ScalarVariable>
    <ScalarVariable name="G5.Q" valueReference="90" description="electrical reactive power" causality="output" variability="continuous" initial="calculated">
      <Real unit="Mvar"/>
    </ScalarVariable>
    <ScalarVariable name="G5.dVtr" valueReference="91" description="Vtr - Vtr0" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G5.dVt" valueReference="92" description="Vt - Vt0" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G5.dOmega" valueReference="93" description="omega - 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G5.dIfd" valueReference="94" description="Ifd - Ifd0" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G6.delta" valueReference="95" description="rotor angle relative to the centre of inertia" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="G6.omega" valueReference="96" description="rotor speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G6.Vt" valueReference="97" description="terminal voltage magnitude" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G6.Vtr" valueReference="98" description="transducer output (measured terminal voltage)" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G6.Efd" valueReference="99" description="field voltage" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G6.Ifd" valueReference="100" description="field current, E'q + (Xd - X'd) Id" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G6.Eqp" valueReference="101" description="q-axis transient emf E'q" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G6.P" valueReference="102" description="electrical active power" causality="output" variability="continuous" initial="calculated">
      <Real unit="MW"/>
    </ScalarVariable>
    <ScalarVariable name="G6.Q" valueReference="103" description="electrical reactive power" causality="output" variability="continuous" initial="calculated">
      <Real unit="Mvar"/>
    </ScalarVariable>
    <ScalarVariable name="G6.dVtr" valueReference="104" description="Vtr - Vtr0" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G6.dVt" valueReference="105" description="Vt - Vt0" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G6.dOmega" valueReference="106" description="omega - 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G6.dIfd" valueReference="107" description="Ifd - Ifd0" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G7.delta" valueReference="108" description="rotor angle relative to the centre of inertia" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="G7.omega" valueReference="109" description="rotor speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G7.Vt" valueReference="110" description="terminal voltage magnitude" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G7.Vtr" valueReference="111" description="transducer output (measured terminal voltage)" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G7.Efd" valueReference="112" description="field voltage" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G7.Ifd" valueReference="113" description="field current, E'q + (Xd - X'd) Id" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G7.Eqp" valueReference="114" description="q-axis transient emf E'q" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G7.P" valueReference="115" description="electrical active power" causality="output" variability="continuous" initial="calculated">
      <Real unit="MW"/>
    </ScalarVariable>
    <ScalarVariable name="G7.Q" valueReference="116" description="electrical reactive power" causality="output" variability="continuous" initial="calculated">
      <Real unit="Mvar"/>
    </ScalarVariable>
    <ScalarVariable name="G7.dVtr" valueReference="117" description="Vtr - Vtr0" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G7.dVt" valueReference="118" description="Vt - Vt0" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G7.dOmega" valueReference="119" description="omega - 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G7.dIfd" valueReference="120" description="Ifd - Ifd0" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G8.delta" valueReference="121" description="rotor angle relative to the centre of inertia" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="G8.omega" valueReference="122" description="rotor speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G8.Vt" valueReference="123" description="terminal voltage magnitude" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G8.Vtr" valueReference="124" description="transducer output (measured terminal voltage)" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G8.Efd" valueReference="125" description="field voltage" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G8.Ifd" valueReference="126" description="field current, E'q + (Xd - X'd) Id" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G8.Eqp" valueReference="127" description="q-axis transient emf E'q" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G8.P" valueReference="128" description="electrical active power" causality="output" variability="continuous" initial="calculated">
      <Real unit="MW"/>
    </ScalarVariable>
    <ScalarVariable name="G8.Q" valueReference="129" description="electrical reactive power" causality="output" variability="continuous" initial="calculated">
      <Real unit="Mvar"/>
    </ScalarVariable>
    <ScalarVariable name="G8.dVtr" valueReference="130" description="Vtr - Vtr0" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G8.dVt" valueReference="131" description="Vt - Vt0" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G8.dOmega" valueReference="132" description="omega - 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G8.dIfd" valueReference="133" description="Ifd - Ifd0" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G9.delta" valueReference="134" description="rotor angle relative to the centre of inertia" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="G9.omega" valueReference="135" description="rotor speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G9.Vt" valueReference="136" description="terminal voltage magnitude" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G9.Vtr" valueReference="137" description="transducer output (measured terminal voltage)" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G9.Efd" valueReference="138" description="field voltage" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G9.Ifd" valueReference="139" description="field current, E'q + (Xd - X'd) Id" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G9.Eqp" valueReference="140" description="q-axis transient emf E'q" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G9.P" valueReference="141" description="electrical active power" causality="output" variability="continuous" initial="calculated">
      <Real unit="MW"/>
    </ScalarVariable>
    <ScalarVariable name="G9.Q" valueReference="142" description="electrical reactive power" causality="output" variability="continuous" initial="calculated">
      <Real unit="Mvar"/>
    </ScalarVariable>
    <ScalarVariable name="G9.dVtr" valueReference="143" description="Vtr - Vtr0" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G9.dVt" valueReference="144" description="Vt - Vt0" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G9.dOmega" valueReference="145" description="omega - 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G9.dIfd" valueReference="146" description="Ifd - Ifd0" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G10.delta" valueReference="147" description="rotor angle relative to the centre of inertia" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="G10.omega" valueReference="148" description="rotor speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G10.Vt" valueReference="149" description="terminal voltage magnitude" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G10.Vtr" valueReference="150" description="transducer output (measured terminal voltage)" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G10.Efd" valueReference="151" description="field voltage" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G10.Ifd" valueReference="152" description="field current, E'q + (Xd - X'd) Id" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G10.Eqp" valueReference="153" description="q-axis transient emf E'q" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G10.P" valueReference="154" description="electrical active power" causality="output" variability="continuous" initial="calculated">
      <Real unit="MW"/>
    </ScalarVariable>
    <ScalarVariable name="G10.Q" valueReference="155" description="electrical reactive power" causality="output" variability="continuous" initial="calculated">
      <Real unit="Mvar"/>
    </ScalarVariable>
    <ScalarVariable name="G10.dVtr" valueReference="156" description="Vtr - Vtr0" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G10.dVt" valueReference="157" description="Vt - Vt0" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G10.dOmega" valueReference="158" description="omega - 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G10.dIfd" valueReference="159" description="Ifd - Ifd0" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="IM3.slip" valueReference="160" description="motor slip" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="IM3.P" valueReference="161" description="electrical active power" causality="output" variability="continuous" initial="calculated">
      <Real unit="MW"/>
    </ScalarVariable>
    <ScalarVariable name="IM4.slip" valueReference="162" description="motor slip" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="IM4.P" valueReference="163" description="electrical active power" causality="output" variability="continuous" initial="calculated">
      <Real unit="MW"/>
    </ScalarVariable>
    <ScalarVariable name="IM7.slip" valueReference="164" description="motor slip" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="IM7.P" valueReference="165" description="electrical active power" causality="output" variability="continuous" initial="calculated">
      <Real unit="MW"/>
    </ScalarVariable>
    <ScalarVariable name="IM8.slip" valueReference="166" description="motor slip" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="IM8.P" valueReference="167" description="electrical active power" causality="output" variability="continuous" initial="calculated">
      <Real unit="MW"/>
    </ScalarVariable>
    <ScalarVariable name="IM12.slip" valueReference="168" description="motor slip" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="IM12.P" valueReference="169" description="electrical active power" causality="output" variability="continuous" initial="calculated">
      <Real unit="MW"/>
    </ScalarVariable>
    <ScalarVariable name="IM15.slip" valueReference="170" description="motor slip" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="IM15.P" valueReference="171" description="electrical active power" causality="output" variability="continuous" initial="calculated">
      <Real unit="MW"/>
    </ScalarVariable>
    <ScalarVariable name="IM16.slip" valueReference="172" description="motor slip" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="IM16.P" valueReference="173" description="electrical active power" causality="output" variability="continuous" initial="calculated">
      <Real unit="MW"/>
    </ScalarVariable>
    <ScalarVariable name="IM18.slip" valueReference="174" description="motor slip" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="IM18.P" valueReference="175" description="electrical active power" causality="output" variability="continuous" initial="calculated">
      <Real unit="MW"/>
    </ScalarVariable>
    <ScalarVariable name="IM20.slip" valueReference="176" description="motor slip" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="IM20.P" valueReference="177" description="electrical active power" causality="output" variability="continuous" initial="calculated">
      <Real unit="MW"/>
    </ScalarVariable>
    <ScalarVariable name="IM21.slip" valueReference="178" description="motor slip" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="IM21.P" valueReference="179" description="electrical active power" causality="output" variability="continuous" initial="calculated">
      <Real unit="MW"/>
    </ScalarVariable>
    <ScalarVariable name="IM23.slip" valueReference="180" description="motor slip" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="IM23.P" valueReference="181" description="electrical active power" causality="output" variability="continuous" initial="calculated">
      <Real unit="MW"/>
    </ScalarVariable>
    <ScalarVariable name="IM24.slip" valueReference="182" description="motor slip" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="IM24.P" valueReference="183" description="electrical active power" causality="output" variability="continuous" initial="calculated">
      <Real unit="MW"/>
    </ScalarVariable>
    <ScalarVariable name="IM25.slip" valueReference="184" description="motor slip" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="IM25.P" valueReference="185" description="electrical active power" causality="output" variability="continuous" initial="calculated">
      <Real unit="MW"/>
    </ScalarVariable>
    <ScalarVariable name="IM26.slip" valueReference="186" description="motor slip" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="IM26.P" valueReference="187" description="electrical active power" causality="output" variability="continuous" initial="calculated">
      <Real unit="MW"/>
    </ScalarVariable>
    <ScalarVariable name="IM27.slip" valueReference="188" description="motor slip" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="IM27.P" valueReference="189" description="electrical active power" causality="output" variability="continuous" initial="calculated">
      <Real unit="MW"/>
    </ScalarVariable>
    <ScalarVariable name="IM28.slip" valueReference="190" description="motor slip" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="IM28.P" valueReference="191" description="electrical active power" causality="output" variability="continuous" initial="calculated">
      <Real unit="MW"/>
    </ScalarVariable>
    <ScalarVariable name="IM29.slip" valueReference="192" description="motor slip" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="IM29.P" valueReference="193" description="electrical active power" causality="output" variability="continuous" initial="calculated">
      <Real unit="MW"/>
    </ScalarVariable>
    <ScalarVariable name="IM30.slip" valueReference="194" description="motor slip" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="IM30.P" valueReference="195" description="electrical active power" causality="output" variability="continuous" initial="calculated">
      <Real unit="MW"/>
    </ScalarVariable>
    <ScalarVariable name="IM31.slip" valueReference="196" description="motor slip" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="IM31.P" valueReference="197" description="electrical active power" causality="output" variability="continuous" initial="calculated">
      <Real unit="MW"/>
    </ScalarVariable>
    <ScalarVariable name="IM32.slip" valueReference="198" description="motor slip" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="IM32.P" valueReference="199" description="electrical active power" causality="output" variability="continuous" initial="calculated">
      <Real unit="MW"/>
    </ScalarVariable>
    <ScalarVariable name="IM33.slip" valueReference="200" description="motor slip" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="IM33.P" valueReference="201" description="electrical active power" causality="output" variability="continuous" initial="calculated">
      <Real unit="MW"/>
    </ScalarVariable>
    <ScalarVariable name="IM34.slip" valueReference="202" description="motor slip" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="IM34.P" valueReference="203" description="electrical active power" causality="output" variability="continuous" initial="calculated">
      <Real unit="MW"/>
    </ScalarVariable>
    <ScalarVariable name="IM35.slip" valueReference="204" description="motor slip" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="IM35.P" valueReference="205" description="electrical active power" causality="output" variability="continuous" initial="calculated">
      <Real unit="MW"/>
    </ScalarVariable>
    <ScalarVariable name="IM36.slip" valueReference="206" description="motor slip" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="IM36.P" valueReference="207" description="electrical active power" causality="output" variability="continuous" initial="calculated">
      <Real unit="MW"/>
    </ScalarVariable>
    <ScalarVariable name="IM37.slip" valueReference="208" description="motor slip" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="IM37.P" valueReference="209" description="electrical active power" causality="output" variability="continuous" initial="calculated">
      <Real unit="MW"/>
    </ScalarVariable>
    <ScalarVariable name="IM38.slip" valueReference="210" description="motor slip" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="IM38.P" valueReference="211" description="electrical active power" causality="output" variability="continuous" initial="calculated">
      <Real unit="MW"/>
    </ScalarVariable>
    <ScalarVariable name="IM39.slip" valueReference="212" description="motor slip" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="IM39.P" valueReference="213" description="electrical active power" causality="output" variability="continuous" initial="calculated">
      <Real unit="MW"/>
    </ScalarVariable>
    <ScalarVariable name="Bus1.Vm" valueReference="214" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="Bus2.Vm" valueReference="215" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="Bus3.Vm" valueReference="216" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="Bus4.Vm" valueReference="217" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="Bus5.Vm" valueReference="218" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="Bus6.Vm" valueReference="219" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="Bus7.Vm" valueReference="220" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="Bus8.Vm" valueReference="221" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="Bus9.Vm" valueReference="222" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="Bus10.Vm" valueReference="223" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="Bus11.Vm" valueReference="224" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="Bus12.Vm" valueReference="225" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="Bus13.Vm" valueReference="226" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="Bus14.Vm" valueReference="227" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="Bus15.Vm" valueReference="228" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="Bus16.Vm" valueReference="229" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="Bus17.Vm" valueReference="230" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="Bus18.Vm" valueReference="231" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="Bus19.Vm" valueReference="232" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="Bus20.Vm" valueReference="233" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="Bus21.Vm" valueReference="234" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="Bus22.Vm" valueReference="235" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="Bus23.Vm" valueReference="236" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="Bus24.Vm" valueReference="237" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="Bus25.Vm" valueReference="238" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="Bus26.Vm" valueReference="239" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="Bus27.Vm" valueReference="240" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="Bus28.Vm" valueReference="241" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="Bus29.Vm" valueReference="242" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="Bus30.Vm" valueReference="243" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="Bus31.Vm" valueReference="244" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="Bus32.Vm" valueReference="245" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="Bus33.Vm" valueReference="246" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="Bus34.Vm" valueReference="247" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="Bus35.Vm" valueReference="248" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="Bus36.Vm" valueReference="249" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="Bus37.Vm" valueReference="250" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="Bus38.Vm" valueReference="251" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="Bus39.Vm" valueReference="252" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="BusF.Vm" valueReference="253" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="lossOfSynchronism" valueReference="0" description="a generator lost synchronism, or the network no longer solves: the run is over" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="motorStalled" valueReference="1" description="at least one motor has stalled" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="G1.excitationMode" valueReference="0" description="0 fixed, 1 avr, 2 external_vc, 3 external_efd, 4 esac1a (IEEE 421.5 ESAC1A inside the plant) (docs/model.md §D2)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="4" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="G1.Ka" valueReference="254" description="static exciter gain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="pu" min="0.0" start="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="G2.excitationMode" valueReference="1" description="0 fixed, 1 avr, 2 external_vc, 3 external_efd, 4 esac1a (IEEE 421.5 ESAC1A inside the plant) (docs/model.md §D2)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="4" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="G2.Ka" valueReference="255" description="static exciter gain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="pu" min="0.0" start="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="G3.excitationMode" valueReference="2" description="0 fixed, 1 avr, 2 external_vc, 3 external_efd, 4 esac1a (IEEE 421.5 ESAC1A inside the plant) (docs/model.md §D2)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="4" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="G3.Ka" valueReference="256" description="static exciter gain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="pu" min="0.0" start="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="G4.excitationMode" valueReference="3" description="0 fixed, 1 avr, 2 external_vc, 3 external_efd, 4 esac1a (IEEE 421.5 ESAC1A inside the plant) (docs/model.md §D2)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="4" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="G4.Ka" valueReference="257" description="static exciter gain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="pu" min="0.0" start="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="G5.excitationMode" valueReference="4" description="0 fixed, 1 avr, 2 external_vc, 3 external_efd, 4 esac1a (IEEE 421.5 ESAC1A inside the plant) (docs/model.md §D2)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="4" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="G5.Ka" valueReference="258" description="static exciter gain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="pu" min="0.0" start="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="G6.excitationMode" valueReference="5" description="0 fixed, 1 avr, 2 external_vc, 3 external_efd, 4 esac1a (IEEE 421.5 ESAC1A inside the plant) (docs/model.md §D2)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="4" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="G6.Ka" valueReference="259" description="static exciter gain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="pu" min="0.0" start="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="G7.excitationMode" valueReference="6" description="0 fixed, 1 avr, 2 external_vc, 3 external_efd, 4 esac1a (IEEE 421.5 ESAC1A inside the plant) (docs/model.md §D2)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="4" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="G7.Ka" valueReference="260" description="static exciter gain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="pu" min="0.0" start="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="G8.excitationMode" valueReference="7" description="0 fixed, 1 avr, 2 external_vc, 3 external_efd, 4 esac1a (IEEE 421.5 ESAC1A inside the plant) (docs/model.md §D2)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="4" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="G8.Ka" valueReference="261" description="static exciter gain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="pu" min="0.0" start="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="G9.excitationMode" valueReference="8" description="0 fixed, 1 avr, 2 external_vc, 3 external_efd, 4 esac1a (IEEE 421.5 ESAC1A inside the plant) (docs/model.md §D2)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="4" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="G9.Ka" valueReference="262" description="static exciter gain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="pu" min="0.0" start="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="G10.excitationMode" valueReference="9" description="0 fixed, 1 avr, 2 external_vc, 3 external_efd, 4 esac1a (IEEE 421.5 ESAC1A inside the plant) (docs/model.md §D2)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="4" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="G10.Ka" valueReference="263" description="static exciter gain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="pu" min="0.0" start="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="event[1].kind" valueReference="10" description="0 none, 1 bus 3-phase fault, 2 bus 2LG fault, 3 line 3-phase fault, 4 line 2LG fault, 5 line trip, 6 load step" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="6" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="event[1].time" valueReference="264" description="instant of the event" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="event[1].bus" valueReference="11" description="bus of a bus fault or load step" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="event[1].from" valueReference="12" description="one end of the line" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="event[1].to" valueReference="13" description="other end of the line" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="event[1].fraction" valueReference="265" description="position along the line from `from` (0..1), or the relative load step" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="event[1].clearTime" valueReference="266" description="instant the fault is cleared" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="1.15"/>
    </ScalarVariable>
    <ScalarVariable name="event[1].tripLine" valueReference="2" description="clear a line fault by tripping the line (else the fault is removed, the line kept)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="event[2].kind" valueReference="14" description="0 none, 1 bus 3-phase fault, 2 bus 2LG fault, 3 line 3-phase fault, 4 line 2LG fault, 5 line trip, 6 load step" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="6" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="event[2].time" valueReference="267" description="instant of the event" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="event[2].bus" valueReference="15" description="bus of a bus fault or load step" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="event[2].from" valueReference="16" description="one end of the line" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="event[2].to" valueReference="17" description="other end of the line" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="event[2].fraction" valueReference="268" description="position along the line from `from` (0..1), or the relative load step" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="event[2].clearTime" valueReference="269" description="instant the fault is cleared" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="1.15"/>
    </ScalarVariable>
    <ScalarVariable name="event[2].tripLine" valueReference="3" description="clear a line fault by tripping the line (else the fault is removed, the line kept)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="event[3].kind" valueReference="18" description="0 none, 1 bus 3-phase fault, 2 bus 2LG fault, 3 line 3-phase fault, 4 line 2LG fault, 5 line trip, 6 load step" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="6" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="event[3].time" valueReference="270" description="instant of the event" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="event[3].bus" valueReference="19" description="bus of a bus fault or load step" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="event[3].from" valueReference="20" description="one end of the line" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="event[3].to" valueReference="21" description="other end of the line" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="event[3].fraction" valueReference="271" description="position along the line from `from` (0..1), or the relative load step" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="event[3].clearTime" valueReference="272" description="instant the fault is cleared" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="1.15"/>
    </ScalarVariable>
    <ScalarVariable name="event[3].tripLine" valueReference="4" description="clear a line fault by tripping the line (else the fault is removed, the line kept)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="event[4].kind" valueReference="22" description="0 none, 1 bus 3-phase fault, 2 bus 2LG fault, 3 line 3-phase fault, 4 line 2LG fault, 5 line trip, 6 load step" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="6" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="event[4].time" valueReference="273" description="instant of the event" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="event[4].bus" valueReference="23" description="bus of a bus fault or load step" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="event[4].from" valueReference="24" description="one end of the line" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="event[4].to" valueReference="25" description="other end of the line" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="event[4].fraction" valueReference="274" description="position along the line from `from` (0..1), or the relative load step" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="event[4].clearTime" valueReference="275" description="instant the fault is cleared" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="1.15"/>
    </ScalarVariable>
    <ScalarVariable name="event[4].tripLine" valueReference="5" description="clear a line fault by tripping the line (else the fault is removed, the line kept)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="integratorStep" valueReference="276" description="internal step of the implicit trapezoidal integrator" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.000001" max="0.1" start="0.005"/>
    </ScalarVariable>
    <ScalarVariable name="lossOfSynchronismAngle" valueReference="277" description="angle separation that counts as loss of synchronism" causality="parameter" variability="fixed" initial="exact">
      <Real unit="deg" min="1.0" start="180.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies="1 2 3"/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies="4 5 6"/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies="7 8 9"/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies=""/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="74" dependencies="10 11 12"/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies=""/>
      <Unknown index="83" dependencies=""/>
      <Unknown index="84" dependencies=""/>
      <Unknown index="85" dependencies=""/>
      <Unknown index="86" dependencies=""/>
      <Unknown index="87" dependencies="13 14 15"/>
      <Unknown index="88" dependencies=""/>
      <Unknown index="89" dependencies=""/>
      <Unknown index="90" dependencies=""/>
      <Unknown index="91" dependencies=""/>
      <Unknown index="92" dependencies=""/>
      <Unknown index="93" dependencies=""/>
      <Unknown index="94" dependencies=""/>
      <Unknown index="95" dependencies=""/>
      <Unknown index="96" dependencies=""/>
      <Unknown index="97" dependencies=""/>
      <Unknown index="98" dependencies=""/>
      <Unknown index="99" dependencies=""/>
      <Unknown index="100" dependencies="16 17 18"/>
      <Unknown index="101" dependencies=""/>
      <Unknown index="102" dependencies=""/>
      <Unknown index="103" dependencies=""/>
      <Unknown index="104" dependencies=""/>
      <Unknown index="105" dependencies=""/>
      <Unknown index="106" dependencies=""/>
      <Unknown index="107" dependencies=""/>
      <Unknown index="108" dependencies=""/>
      <Unknown index="109" dependencies=""/>
      <Unknown index="110" dependencies=""/>
      <Unknown index="111" dependencies=""/>
      <Unknown index="112" dependencies=""/>
      <Unknown index="113" dependencies="19 20 21"/>
      <Unknown index="114" dependencies=""/>
      <Unknown index="115" dependencies=""/>
      <Unknown index="116" dependencies=""/>
      <Unknown index="117" dependencies=""/>
      <Unknown index="118" dependencies=""/>
      <Unknown index="119" dependencies=""/>
      <Unknown index="120" dependencies=""/>
      <Unknown index="121" dependencies=""/>
      <Unknown index="122" dependencies=""/>
      <Unknown index="123" dependencies=""/>
      <Unknown index="124" dependencies=""/>
      <Unknown index="125" dependencies=""/>
      <Unknown index="126" dependencies="22 23 24"/>
      <Unknown index="127" dependencies=""/>
      <Unknown index="128" dependencies=""/>
      <Unknown index="129" dependencies=""/>
      <Unknown index="130" dependencies=""/>
      <Unknown index="131" dependencies=""/>
      <Unknown index="132" dependencies=""/>
      <Unknown index="133" dependencies=""/>
      <Unknown index="134" dependencies=""/>
      <Unknown index="135" dependencies=""/>
      <Unknown index="136" dependencies=""/>
      <Unknown index="137" dependencies=""/>
      <Unknown index="138" dependencies=""/>
      <Unknown index="139" dependencies="25 26 27"/>
      <Unknown index="140" dependencies=""/>
      <Unknown index="141" dependencies=""/>
      <Unknown index="142" dependencies=""/>
      <Unknown index="143" dependencies=""/>
      <Unknown index="144" dependencies=""/>
      <Unknown index="145" dependencies=""/>
      <Unknown index="146" dependencies=""/>
      <Unknown index="147" dependencies=""/>
      <Unknown index="148" dependencies=""/>
      <Unknown index="149" dependencies=""/>
      <Unknown index="150" dependencies=""/>
      <Unknown index="151" dependencies=""/>
      <Unknown index="152" dependencies="28 29 30"/>
      <Unknown index="153" dependencies=""/>
      <Unknown index="154" dependencies=""/>
      <Unknown index="155" dependencies=""/>
      <Unknown index="156" dependencies=""/>
      <Unknown index="157" dependencies=""/>
      <Unknown index="158" dependencies=""/>
      <Unknown index="159" dependencies=""/>
      <Unknown index="160" dependencies=""/>
      <Unknown index="161" dependencies=""/>
      <Unknown index="162" dependencies=""/>
      <Unknown index="163" dependencies=""/>
      <Unknown index="164" dependencies=""/>
      <Unknown index="165" dependencies=""/>
      <Unknown index="166" dependencies=""/>
      <Unknown index="167" dependencies=""/>
      <Unknown index="168" dependencies=""/>
      <Unknown index="169" dependencies=""/>
      <Unknown index="170" dependencies=""/>
      <Unknown index="171" dependencies=""/>
      <Unknown index="172" dependencies=""/>
      <Unknown index="173" dependencies=""/>
      <Unknown index="174" dependencies=""/>
      <Unknown index="175" dependencies=""/>
      <Unknown index="176" dependencies=""/>
      <Unknown index="177" dependencies=""/>
      <Unknown index="178" dependencies=""/>
      <Unknown index="179" dependencies=""/>
      <Unknown index="180" dependencies=""/>
      <Unknown index="181" dependencies=""/>
      <Unknown index="182" dependencies=""/>
      <Unknown index="183" dependencies=""/>
      <Unknown index="184" dependencies=""/>
      <Unknown index="185" dependencies=""/>
      <Unknown index="186" dependencies=""/>
      <Unknown index="187" dependencies=""/>
      <Unknown index="188" dependencies=""/>
      <Unknown index="189" dependencies=""/>
      <Unknown index="190" dependencies=""/>
      <Unknown index="191" dependencies=""/>
      <Unknown index="192" dependencies=""/>
      <Unknown index="193" dependencies=""/>
      <Unknown index="194" dependencies=""/>
      <Unknown index="195" dependencies=""/>
      <Unknown index="196" dependencies=""/>
      <Unknown index="197" dependencies=""/>
      <Unknown index="198" dependencies=""/>
      <Unknown index="199" dependencies=""/>
      <Unknown index="200" dependencies=""/>
      <Unknown index="201" dependencies=""/>
      <Unknown index="202" dependencies=""/>
      <Unknown index="203" dependencies=""/>
      <Unknown index="204" dependencies=""/>
      <Unknown index="205" dependencies=""/>
      <Unknown index="206" dependencies=""/>
      <Unknown index="207" dependencies=""/>
      <Unknown index="208" dependencies=""/>
      <Unknown index="209" dependencies=""/>
      <Unknown index="210" dependencies=""/>
      <Unknown index="211" dependencies=""/>
      <Unknown index="212" dependencies=""/>
      <Unknown index="213" dependencies=""/>
      <Unknown index="214" dependencies=""/>
      <Unknown index="215" dependencies=""/>
      <Unknown index="216" dependencies=""/>
      <Unknown index="217" dependencies=""/>
      <Unknown index="218" dependencies=""/>
      <Unknown index="219" dependencies=""/>
      <Unknown index="220" dependencies=""/>
      <Unknown index="221" dependencies=""/>
      <Unknown index="222" dependencies=""/>
      <Unknown index="223" dependencies=""/>
      <Unknown index="224" dependencies=""/>
      <Unknown index="225" dependencies=""/>
      <Unknown index="226" dependencies=""/>
      <Unknown index="227" dependencies=""/>
      <Unknown index="228" dependencies=""/>
      <Unknown index="229" dependencies=""/>
      <Unknown index="230" dependencies=""/>
      <Unknown index="231" dependencies=""/>
      <Unknown index="232" dependencies=""/>
      <Unknown index="233" dependencies=""/>
      <Unknown index="234" dependencies=""/>
      <Unknown index="235" dependencies=""/>
      <Unknown index="236" dependencies=""/>
      <Unknown index="237" dependencies=""/>
      <Unknown index="238" dependencies=""/>
      <Unknown index="239" dependencies=""/>
      <Unknown index="240" dependencies=""/>
      <Unknown index="241" dependencies=""/>
      <Unknown index="242" dependencies=""/>
      <Unknown index="243" dependencies=""/>
      <Unknown index="244" dependencies=""/>
      <Unknown index="245" dependencies=""/>
      <Unknown index="246" dependencies=""/>
      <Unknown index="247" dependencies=""/>
      <Unknown index="248" dependencies=""/>
      <Unknown index="249" dependencies=""/>
      <Unknown index="250" dependencies=""/>
      <Unknown index="251" dependencies=""/>
      <Unknown index="252" dependencies=""/>
      <Unknown index="253" dependencies=""/>
      <Unknown index="254" dependencies=""/>
      <Unknown index="255" dependencies=""/>
      <Unknown index="256" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="186"/>
      <Unknown index="187"/>
      <Unknown index="188"/>
      <Unknown index="189"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="192"/>
      <Unknown index="193"/>
      <Unknown index="194"/>
      <Unknown index="195"/>
      <Unknown index="196"/>
      <Unknown index="197"/>
      <Unknown index="198"/>
      <Unknown index="199"/>
      <Unknown index="200"/>
      <Unknown index="201"/>
      <Unknown index="202"/>
      <Unknown index="203"/>
      <Unknown index="204"/>
      <Unknown index="205"/>
      <Unknown index="206"/>
      <Unknown index="207"/>
      <Unknown index="208"/>
      <Unknown index="209"/>
      <Unknown index="210"/>
      <Unknown index="211"/>
      <Unknown index="212"/>
      <Unknown index="213"/>
      <Unknown index="214"/>
      <Unknown index="215"/>
      <Unknown index="216"/>
      <Unknown index="217"/>
      <Unknown index="218"/>
      <Unknown index="219"/>
      <Unknown index="220"/>
      <Unknown index="221"/>
      <Unknown index="222"/>
      <Unknown index="223"/>
      <Unknown index="224"/>
      <Unknown index="225"/>
      <Unknown index="226"/>
      <Unknown index="227"/>
      <Unknown index="228"/>
      <Unknown index="229"/>
      <Unknown index="230"/>
      <Unknown index="231"/>
      <Unknown index="232"/>
      <Unknown index="233"/>
      <Unknown index="234"/>
      <Unknown index="235"/>
      <Unknown index="236"/>
      <Unknown index="237"/>
      <Unknown index="238"/>
      <Unknown index="239"/>
      <Unknown index="240"/>
      <Unknown index="241"/>
      <Unknown index="242"/>
      <Unknown index="243"/>
      <Unknown index="244"/>
      <Unknown index="245"/>
      <Unknown index="246"/>
      <Unknown index="247"/>
      <Unknown index="248"/>
      <Unknown index="249"/>
      <Unknown index="250"/>
      <Unknown index="251"/>
      <Unknown index="252"/>
      <Unknown index="253"/>
      <Unknown index="254"/>
      <Unknown index="255"/>
      <Unknown index="256"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
