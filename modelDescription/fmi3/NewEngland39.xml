<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="NewEngland39" description="New England 39-bus system with induction-motor loads (reference plant of gridfmu): one-axis generators, static exciters, motors, composite loads, disturbances" generationTool="gridfmu 0.1.0" instantiationToken="{aac51ab2-9a0a-5f7b-8497-c53bcb8886f2}" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="NewEngland39" canHandleVariableCommunicationStepSize="true" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" hasEventMode="false" providesIntermediateUpdate="false" canReturnEarlyAfterIntermediateUpdate="false"/>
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
    <Category name="logStatusWarning" description="Messages of calls that return fmi3Warning"/>
    <Category name="logStatusError" description="Messages of calls that return fmi3Error or fmi3Discard"/>
    <Category name="logStatusFatal" description="Messages of calls that return fmi3Fatal"/>
    <Category name="logAll" description="Everything, including call traces"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="20.0" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous" description="Simulation time"/>
    <Float64 name="G1.Vc" valueReference="1" description="supplementary voltage-control signal (mode external_vc)" causality="input" variability="continuous" unit="pu" start="0.0"/>
    <Float64 name="G1.Vs" valueReference="2" description="stabiliser signal added at the exciter input (modes avr, external_vc)" causality="input" variability="continuous" unit="pu" start="0.0"/>
    <Float64 name="G1.dEfd" valueReference="3" description="field-voltage deviation (mode external_efd)" causality="input" variability="continuous" unit="pu" start="0.0"/>
    <Float64 name="G2.Vc" valueReference="4" description="supplementary voltage-control signal (mode external_vc)" causality="input" variability="continuous" unit="pu" start="0.0"/>
    <Float64 name="G2.Vs" valueReference="5" description="stabiliser signal added at the exciter input (modes avr, external_vc)" causality="input" variability="continuous" unit="pu" start="0.0"/>
    <Float64 name="G2.dEfd" valueReference="6" description="field-voltage deviation (mode external_efd)" causality="input" variability="continuous" unit="pu" start="0.0"/>
    <Float64 name="G3.Vc" valueReference="7" description="supplementary voltage-control signal (mode external_vc)" causality="input" variability="continuous" unit="pu" start="0.0"/>
    <Float64 name="G3.Vs" valueReference="8" description="stabiliser signal added at the exciter input (modes avr, external_vc)" causality="input" variability="continuous" unit="pu" start="0.0"/>
    <Float64 name="G3.dEfd" valueReference="9" description="field-voltage deviation (mode external_efd)" causality="input" variability="continuous" unit="pu" start="0.0"/>
    <Float64 name="G4.Vc" valueReference="10" description="supplementary voltage-control signal (mode external_vc)" causality="input" variability="continuous" unit="pu" start="0.0"/>
    <Float64 name="G4.Vs" valueReference="11" description="stabiliser signal added at the exciter input (modes avr, external_vc)" causality="input" variability="continuous" unit="pu" start="0.0"/>
    <Float64 name="G4.dEfd" valueReference="12" description="field-voltage deviation (mode external_efd)" causality="input" variability="continuous" unit="pu" start="0.0"/>
    <Float64 name="G5.Vc" valueReference="13" description="supplementary voltage-control signal (mode external_vc)" causality="input" variability="continuous" unit="pu" start="0.0"/>
    <Float64 name="G5.Vs" valueReference="14" description="stabiliser signal added at the exciter input (modes avr, external_vc)" causality="input" variability="continuous" unit="pu" start="0.0"/>
    <Float64 name="G5.dEfd" valueReference="15" description="field-voltage deviation (mode external_efd)" causality="input" variability="continuous" unit="pu" start="0.0"/>
    <Float64 name="G6.Vc" valueReference="16" description="supplementary voltage-control signal (mode external_vc)" causality="input" variability="continuous" unit="pu" start="0.0"/>
    <Float64 name="G6.Vs" valueReference="17" description="stabiliser signal added at the exciter input (modes avr, external_vc)" causality="input" variability="continuous" unit="pu" start="0.0"/>
    <Float64 name="G6.dEfd" valueReference="18" description="field-voltage deviation (mode external_efd)" causality="input" variability="continuous" unit="pu" start="0.0"/>
    <Float64 name="G7.Vc" valueReference="19" description="supplementary voltage-control signal (mode external_vc)" causality="input" variability="continuous" unit="pu" start="0.0"/>
    <Float64 name="G7.Vs" valueReference="20" description="stabiliser signal added at the exciter input (modes avr, external_vc)" causality="input" variability="continuous" unit="pu" start="0.0"/>
    <Float64 name="G7.dEfd" valueReference="21" description="field-voltage deviation (mode external_efd)" causality="input" variability="continuous" unit="pu" start="0.0"/>
    <Float64 name="G8.Vc" valueReference="22" description="supplementary voltage-control signal (mode external_vc)" causality="input" variability="continuous" unit="pu" start="0.0"/>
    <Float64 name="G8.Vs" valueReference="23" description="stabiliser signal added at the exciter input (modes avr, external_vc)" causality="input" variability="continuous" unit="pu" start="0.0"/>
    <Float64 name="G8.dEfd" valueReference="24" description="field-voltage deviation (mode external_efd)" causality="input" variability="continuous" unit="pu" start="0.0"/>
    <Float64 name="G9.Vc" valueReference="25" description="supplementary voltage-control signal (mode external_vc)" causality="input" variability="continuous" unit="pu" start="0.0"/>
    <Float64 name="G9.Vs" valueReference="26" description="stabiliser signal added at the exciter input (modes avr, external_vc)" causality="input" variability="continuous" unit="pu" start="0.0"/>
    <Float64 name="G9.dEfd" valueReference="27" description="field-voltage deviation (mode external_efd)" causality="input" variability="continuous" unit="pu" start="0.0"/>
    <Float64 name="G10.Vc" valueReference="28" description="supplementary voltage-control signal (mode external_vc)" causality="input" variability="continuous" unit="pu" start="0.0"/>
    <Float64 name="G10.Vs" valueReference="29" description="stabiliser signal added at the exciter input (modes avr, external_vc)" causality="input" variability="continuous" unit="pu" start="0.0"/>
    <Float64 name="G10.dEfd" valueReference="30" description="field-voltage deviation (mode external_efd)" causality="input" variability="continuous" unit="pu" start="0.0"/>
    <Float64 name="G1.delta" valueReference="31" description="rotor angle relative to the centre of inertia" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="G1.omega" valueReference="32" description="rotor speed" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G1.Vt" valueReference="33" description="terminal voltage magnitude" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G1.Vtr" valueReference="34" description="transducer output (measured terminal voltage)" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G1.Efd" valueReference="35" description="field voltage" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G1.Ifd" valueReference="36" description="field current, E'q + (Xd - X'd) Id" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G1.Eqp" valueReference="37" description="q-axis transient emf E'q" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G1.P" valueReference="38" description="electrical active power" causality="output" variability="continuous" initial="calculated" unit="MW"/>
    <Float64 name="G1.Q" valueReference="39" description="electrical reactive power" causality="output" variability="continuous" initial="calculated" unit="Mvar"/>
    <Float64 name="G1.dVtr" valueReference="40" description="Vtr - Vtr0" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G1.dVt" valueReference="41" description="Vt - Vt0" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G1.dOmega" valueReference="42" description="omega - 1" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G1.dIfd" valueReference="43" description="Ifd - Ifd0" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G2.delta" valueReference="44" description="rotor angle relative to the centre of inertia" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="G2.omega" valueReference="45" description="rotor speed" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G2.Vt" valueReference="46" description="terminal voltage magnitude" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G2.Vtr" valueReference="47" description="transducer output (measured terminal voltage)" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G2.Efd" valueReference="48" description="field voltage" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G2.Ifd" valueReference="49" description="field current, E'q + (Xd - X'd) Id" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G2.Eqp" valueReference="50" description="q-axis transient emf E'q" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G2.P" valueReference="51" description="electrical active power" causality="output" variability="continuous" initial="calculated" unit="MW"/>
    <Float64 name="G2.Q" valueReference="52" description="electrical reactive power" causality="output" variability="continuous" initial="calculated" unit="Mvar"/>
    <Float64 name="G2.dVtr" valueReference="53" description="Vtr - Vtr0" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G2.dVt" valueReference="54" description="Vt - Vt0" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G2.dOmega" valueReference="55" description="omega - 1" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G2.dIfd" valueReference="56" description="Ifd - Ifd0" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G3.delta" valueReference="57" description="rotor angle relative to the centre of inertia" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="G3.omega" valueReference="58" description="rotor speed" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G3.Vt" valueReference="59" description="terminal voltage magnitude" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G3.Vtr" valueReference="60" description="transducer output (measured terminal voltage)" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G3.Efd" valueReference="61" description="field voltage" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G3.Ifd" valueReference="62" description="field current, E'q + (Xd - X'd) Id" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G3.Eqp" valueReference="63" description="q-axis transient emf E'q" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G3.P" valueReference="64" description="electrical active power" causality="output" variability="continuous" initial="calculated" unit="MW"/>
    <Float64 name="G3.Q" valueReference="65" description="electrical reactive power" causality="output" variability="continuous" initial="calculated" unit="Mvar"/>
    <Float64 name="G3.dVtr" valueReference="66" description="Vtr - Vtr0" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G3.dVt" valueReference="67" description="Vt - Vt0" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G3.dOmega" valueReference="68" description="omega - 1" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G3.dIfd" valueReference="69" description="Ifd - Ifd0" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G4.delta" valueReference="70" description="rotor angle relative to the centre of inertia" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="G4.omega" valueReference="71" description="rotor speed" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G4.Vt" valueReference="72" description="terminal voltage magnitude" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G4.Vtr" valueReference="73" description="transducer output (measured terminal voltage)" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G4.Efd" valueReference="74" description="field voltage" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G4.Ifd" valueReference="75" description="field current, E'q + (Xd - X'd) Id" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G4.Eqp" valueReference="76" description="q-axis transient emf E'q" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G4.P" valueReference="77" description="electrical active power" causality="output" variability="continuous" initial="calculated" unit="MW"/>
    <Float64 name="G4.Q" valueReference="78" description="electrical reactive power" causality="output" variability="continuous" initial="calculated" unit="Mvar"/>
    <Float64 name="G4.dVtr" valueReference="79" description="Vtr - Vtr0" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G4.dVt" valueReference="80" description="Vt - Vt0" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G4.dOmega" valueReference="81" description="omega - 1" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G4.dIfd" valueReference="82" description="Ifd - Ifd0" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G5.delta" valueReference="83" description="rotor angle relative to the centre of inertia" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="G5.omega" valueReference="84" description="rotor speed" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G5.Vt" valueReference="85" description="terminal voltage magnitude" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G5.Vtr" valueReference="86" description="transducer output (measured terminal voltage)" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G5.Efd" valueReference="87" description="field voltage" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G5.Ifd" valueReference="88" description="field current, E'q + (Xd - X'd) Id" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G5.Eqp" valueReference="89" description="q-axis transient emf E'q" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G5.P" valueReference="90" description="electrical active power" causality="output" variability="continuous" initial="calculated" unit="MW"/>
    <Float64 name="G5.Q" valueReference="91" description="electrical reactive power" causality="output" variability="continuous" initial="calculated" unit="Mvar"/>
    <Float64 name="G5.dVtr" valueReference="92" description="Vtr - Vtr0" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G5.dVt" valueReference="93" description="Vt - Vt0" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G5.dOmega" valueReference="94" description="omega - 1" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G5.dIfd" valueReference="95" description="Ifd - Ifd0" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G6.delta" valueReference="96" description="rotor angle relative to the centre of inertia" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="G6.omega" valueReference="97" description="rotor speed" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G6.Vt" valueReference="98" description="terminal voltage magnitude" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G6.Vtr" valueReference="99" description="transducer output (measured terminal voltage)" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G6.Efd" valueReference="100" description="field voltage" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G6.Ifd" valueReference="101" description="field current, E'q + (Xd - X'd) Id" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G6.Eqp" valueReference="102" description="q-axis transient emf E'q" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G6.P" valueReference="103" description="electrical active power" causality="output" variability="continuous" initial="calculated" unit="MW"/>
    <Float64 name="G6.Q" valueReference="104" description="electrical reactive power" causality="output" variability="continuous" initial="calculated" unit="Mvar"/>
    <Float64 name="G6.dVtr" valueReference="105" description="Vtr - Vtr0" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G6.dVt" valueReference="106" description="Vt - Vt0" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G6.dOmega" valueReference="107" description="omega - 1" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G6.dIfd" valueReference="108" description="Ifd - Ifd0" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G7.delta" valueReference="109" description="rotor angle relative to the centre of inertia" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="G7.omega" valueReference="110" description="rotor speed" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G7.Vt" valueReference="111" description="terminal voltage magnitude" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G7.Vtr" valueReference="112" description="transducer output (measured terminal voltage)" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G7.Efd" valueReference="113" description="field voltage" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G7.Ifd" valueReference="114" description="field current, E'q + (Xd - X'd) Id" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G7.Eqp" valueReference="115" description="q-axis transient emf E'q" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G7.P" valueReference="116" description="electrical active power" causality="output" variability="continuous" initial="calculated" unit="MW"/>
    <Float64 name="G7.Q" valueReference="117" description="electrical reactive power" causality="output" variability="continuous" initial="calculated" unit="Mvar"/>
    <Float64 name="G7.dVtr" valueReference="118" description="Vtr - Vtr0" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G7.dVt" valueReference="119" description="Vt - Vt0" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G7.dOmega" valueReference="120" description="omega - 1" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G7.dIfd" valueReference="121" description="Ifd - Ifd0" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G8.delta" valueReference="122" description="rotor angle relative to the centre of inertia" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="G8.omega" valueReference="123" description="rotor speed" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G8.Vt" valueReference="124" description="terminal voltage magnitude" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G8.Vtr" valueReference="125" description="transducer output (measured terminal voltage)" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G8.Efd" valueReference="126" description="field voltage" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G8.Ifd" valueReference="127" description="field current, E'q + (Xd - X'd) Id" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G8.Eqp" valueReference="128" description="q-axis transient emf E'q" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G8.P" valueReference="129" description="electrical active power" causality="output" variability="continuous" initial="calculated" unit="MW"/>
    <Float64 name="G8.Q" valueReference="130" description="electrical reactive power" causality="output" variability="continuous" initial="calculated" unit="Mvar"/>
    <Float64 name="G8.dVtr" valueReference="131" description="Vtr - Vtr0" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G8.dVt" valueReference="132" description="Vt - Vt0" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G8.dOmega" valueReference="133" description="omega - 1" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G8.dIfd" valueReference="134" description="Ifd - Ifd0" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G9.delta" valueReference="135" description="rotor angle relative to the centre of inertia" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="G9.omega" valueReference="136" description="rotor speed" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G9.Vt" valueReference="137" description="terminal voltage magnitude" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G9.Vtr" valueReference="138" description="transducer output (measured terminal voltage)" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G9.Efd" valueReference="139" description="field voltage" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G9.Ifd" valueReference="140" description="field current, E'q + (Xd - X'd) Id" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G9.Eqp" valueReference="141" description="q-axis transient emf E'q" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G9.P" valueReference="142" description="electrical active power" causality="output" variability="continuous" initial="calculated" unit="MW"/>
    <Float64 name="G9.Q" valueReference="143" description="electrical reactive power" causality="output" variability="continuous" initial="calculated" unit="Mvar"/>
    <Float64 name="G9.dVtr" valueReference="144" description="Vtr - Vtr0" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G9.dVt" valueReference="145" description="Vt - Vt0" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G9.dOmega" valueReference="146" description="omega - 1" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G9.dIfd" valueReference="147" description="Ifd - Ifd0" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G10.delta" valueReference="148" description="rotor angle relative to the centre of inertia" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="G10.omega" valueReference="149" description="rotor speed" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G10.Vt" valueReference="150" description="terminal voltage magnitude" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G10.Vtr" valueReference="151" description="transducer output (measured terminal voltage)" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G10.Efd" valueReference="152" description="field voltage" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G10.Ifd" valueReference="153" description="field current, E'q + (Xd - X'd) Id" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G10.Eqp" valueReference="154" description="q-axis transient emf E'q" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G10.P" valueReference="155" description="electrical active power" causality="output" variability="continuous" initial="calculated" unit="MW"/>
    <Float64 name="G10.Q" valueReference="156" description="electrical reactive power" causality="output" variability="continuous" initial="calculated" unit="Mvar"/>
    <Float64 name="G10.dVtr" valueReference="157" description="Vtr - Vtr0" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G10.dVt" valueReference="158" description="Vt - Vt0" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G10.dOmega" valueReference="159" description="omega - 1" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G10.dIfd" valueReference="160" description="Ifd - Ifd0" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="IM3.slip" valueReference="161" description="motor slip" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="IM3.P" valueReference="162" description="electrical active power" causality="output" variability="continuous" initial="calculated" unit="MW"/>
    <Float64 name="IM4.slip" valueReference="163" description="motor slip" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="IM4.P" valueReference="164" description="electrical active power" causality="output" variability="continuous" initial="calculated" unit="MW"/>
    <Float64 name="IM7.slip" valueReference="165" description="motor slip" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="IM7.P" valueReference="166" description="electrical active power" causality="output" variability="continuous" initial="calculated" unit="MW"/>
    <Float64 name="IM8.slip" valueReference="167" description="motor slip" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="IM8.P" valueReference="168" description="electrical active power" causality="output" variability="continuous" initial="calculated" unit="MW"/>
    <Float64 name="IM12.slip" valueReference="169" description="motor slip" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="IM12.P" valueReference="170" description="electrical active power" causality="output" variability="continuous" initial="calculated" unit="MW"/>
    <Float64 name="IM15.slip" valueReference="171" description="motor slip" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="IM15.P" valueReference="172" description="electrical active power" causality="output" variability="continuous" initial="calculated" unit="MW"/>
    <Float64 name="IM16.slip" valueReference="173" description="motor slip" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="IM16.P" valueReference="174" description="electrical active power" causality="output" variability="continuous" initial="calculated" unit="MW"/>
    <Float64 name="IM18.slip" valueReference="175" description="motor slip" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="IM18.P" valueReference="176" description="electrical active power" causality="output" variability="continuous" initial="calculated" unit="MW"/>
    <Float64 name="IM20.slip" valueReference="177" description="motor slip" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="IM20.P" valueReference="178" description="electrical active power" causality="output" variability="continuous" initial="calculated" unit="MW"/>
    <Float64 name="IM21.slip" valueReference="179" description="motor slip" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="IM21.P" valueReference="180" description="electrical active power" causality="output" variability="continuous" initial="calculated" unit="MW"/>
    <Float64 name="IM23.slip" valueReference="181" description="motor slip" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="IM23.P" valueReference="182" description="electrical active power" causality="output" variability="continuous" initial="calculated" unit="MW"/>
    <Float64 name="IM24.slip" valueReference="183" description="motor slip" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="IM24.P" valueReference="184" description="electrical active power" causality="output" variability="continuous" initial="calculated" unit="MW"/>
    <Float64 name="IM25.slip" valueReference="185" description="motor slip" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="IM25.P" valueReference="186" description="electrical active power" causality="output" variability="continuous" initial="calculated" unit="MW"/>
    <Float64 name="IM26.slip" valueReference="187" description="motor slip" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="IM26.P" valueReference="188" description="electrical active power" causality="output" variability="continuous" initial="calculated" unit="MW"/>
    <Float64 name="IM27.slip" valueReference="189" description="motor slip" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="IM27.P" valueReference="190" description="electrical active power" causality="output" variability="continuous" initial="calculated" unit="MW"/>
    <Float64 name="IM28.slip" valueReference="191" description="motor slip" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="IM28.P" valueReference="192" description="electrical active power" causality="output" variability="continuous" initial="calculated" unit="MW"/>
    <Float64 name="IM29.slip" valueReference="193" description="motor slip" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="IM29.P" valueReference="194" description="electrical active power" causality="output" variability="continuous" initial="calculated" unit="MW"/>
    <Float64 name="IM30.slip" valueReference="195" description="motor slip" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="IM30.P" valueReference="196" description="electrical active power" causality="output" variability="continuous" initial="calculated" unit="MW"/>
    <Float64 name="IM31.slip" valueReference="197" description="motor slip" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="IM31.P" valueReference="198" description="electrical active power" causality="output" variability="continuous" initial="calculated" unit="MW"/>
    <Float64 name="IM32.slip" valueReference="199" description="motor slip" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="IM32.P" valueReference="200" description="electrical active power" causality="output" variability="continuous" initial="calculated" unit="MW"/>
    <Float64 name="IM33.slip" valueReference="201" description="motor slip" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="IM33.P" valueReference="202" description="electrical active power" causality="output" variability="continuous" initial="calculated" unit="MW"/>
    <Float64 name="IM34.slip" valueReference="203" description="motor slip" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="IM34.P" valueReference="204" description="electrical active power" causality="output" variability="continuous" initial="calculated" unit="MW"/>
    <Float64 name="IM35.slip" valueReference="205" description="motor slip" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="IM35.P" valueReference="206" description="electrical active power" causality="output" variability="continuous" initial="calculated" unit="MW"/>
    <Float64 name="IM36.slip" valueReference="207" description="motor slip" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="IM36.P" valueReference="208" description="electrical active power" causality="output" variability="continuous" initial="calculated" unit="MW"/>
    <Float64 name="IM37.slip" valueReference="209" description="motor slip" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="IM37.P" valueReference="210" description="electrical active power" causality="output" variability="continuous" initial="calculated" unit="MW"/>
    <Float64 name="IM38.slip" valueReference="211" description="motor slip" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="IM38.P" valueReference="212" description="electrical active power" causality="output" variability="continuous" initial="calculated" unit="MW"/>
    <Float64 name="IM39.slip" valueReference="213" description="motor slip" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="IM39.P" valueReference="214" description="electrical active power" causality="output" variability="continuous" initial="calculated" unit="MW"/>
    <Float64 name="Bus1.Vm" valueReference="215" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="Bus2.Vm" valueReference="216" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="Bus3.Vm" valueReference="217" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="Bus4.Vm" valueReference="218" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="Bus5.Vm" valueReference="219" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="Bus6.Vm" valueReference="220" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="Bus7.Vm" valueReference="221" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="Bus8.Vm" valueReference="222" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="Bus9.Vm" valueReference="223" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="Bus10.Vm" valueReference="224" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="Bus11.Vm" valueReference="225" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="Bus12.Vm" valueReference="226" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="Bus13.Vm" valueReference="227" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="Bus14.Vm" valueReference="228" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="Bus15.Vm" valueReference="229" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="Bus16.Vm" valueReference="230" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="Bus17.Vm" valueReference="231" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="Bus18.Vm" valueReference="232" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="Bus19.Vm" valueReference="233" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="Bus20.Vm" valueReference="234" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="Bus21.Vm" valueReference="235" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="Bus22.Vm" valueReference="236" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="Bus23.Vm" valueReference="237" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="Bus24.Vm" valueReference="238" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="Bus25.Vm" valueReference="239" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="Bus26.Vm" valueReference="240" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="Bus27.Vm" valueReference="241" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="Bus28.Vm" valueReference="242" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="Bus29.Vm" valueReference="243" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="Bus30.Vm" valueReference="244" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="Bus31.Vm" valueReference="245" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="Bus32.Vm" valueReference="246" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="Bus33.Vm" valueReference="247" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="Bus34.Vm" valueReference="248" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="Bus35.Vm" valueReference="249" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="Bus36.Vm" valueReference="250" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="Bus37.Vm" valueReference="251" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="Bus38.Vm" valueReference="252" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="Bus39.Vm" valueReference="253" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="BusF.Vm" valueReference="254" description="bus voltage magnitude" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Boolean name="lossOfSynchronism" valueReference="255" description="a generator lost synchronism, or the network no longer solves: the run is over" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="motorStalled" valueReference="256" description="at least one motor has stalled" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="G1.excitationMode" valueReference="257" description="0 fixed, 1 avr, 2 external_vc, 3 external_efd, 4 esac1a (IEEE 421.5 ESAC1A inside the plant) (docs/model.md §D2)" causality="parameter" variability="fixed" initial="exact" min="0" max="4" start="1"/>
    <Float64 name="G1.Ka" valueReference="258" description="static exciter gain" causality="parameter" variability="fixed" initial="exact" unit="pu" min="0.0" start="50.0"/>
    <Int32 name="G2.excitationMode" valueReference="259" description="0 fixed, 1 avr, 2 external_vc, 3 external_efd, 4 esac1a (IEEE 421.5 ESAC1A inside the plant) (docs/model.md §D2)" causality="parameter" variability="fixed" initial="exact" min="0" max="4" start="1"/>
    <Float64 name="G2.Ka" valueReference="260" description="static exciter gain" causality="parameter" variability="fixed" initial="exact" unit="pu" min="0.0" start="50.0"/>
    <Int32 name="G3.excitationMode" valueReference="261" description="0 fixed, 1 avr, 2 external_vc, 3 external_efd, 4 esac1a (IEEE 421.5 ESAC1A inside the plant) (docs/model.md §D2)" causality="parameter" variability="fixed" initial="exact" min="0" max="4" start="1"/>
    <Float64 name="G3.Ka" valueReference="262" description="static exciter gain" causality="parameter" variability="fixed" initial="exact" unit="pu" min="0.0" start="50.0"/>
    <Int32 name="G4.excitationMode" valueReference="263" description="0 fixed, 1 avr, 2 external_vc, 3 external_efd, 4 esac1a (IEEE 421.5 ESAC1A inside the plant) (docs/model.md §D2)" causality="parameter" variability="fixed" initial="exact" min="0" max="4" start="2"/>
    <Float64 name="G4.Ka" valueReference="264" description="static exciter gain" causality="parameter" variability="fixed" initial="exact" unit="pu" min="0.0" start="50.0"/>
    <Int32 name="G5.excitationMode" valueReference="265" description="0 fixed, 1 avr, 2 external_vc, 3 external_efd, 4 esac1a (IEEE 421.5 ESAC1A inside the plant) (docs/model.md §D2)" causality="parameter" variability="fixed" initial="exact" min="0" max="4" start="1"/>
    <Float64 name="G5.Ka" valueReference="266" description="static exciter gain" causality="parameter" variability="fixed" initial="exact" unit="pu" min="0.0" start="50.0"/>
    <Int32 name="G6.excitationMode" valueReference="267" description="0 fixed, 1 avr, 2 external_vc, 3 external_efd, 4 esac1a (IEEE 421.5 ESAC1A inside the plant) (docs/model.md §D2)" causality="parameter" variability="fixed" initial="exact" min="0" max="4" start="1"/>
    <Float64 name="G6.Ka" valueReference="268" description="static exciter gain" causality="parameter" variability="fixed" initial="exact" unit="pu" min="0.0" start="50.0"/>
    <Int32 name="G7.excitationMode" valueReference="269" description="0 fixed, 1 avr, 2 external_vc, 3 external_efd, 4 esac1a (IEEE 421.5 ESAC1A inside the plant) (docs/model.md §D2)" causality="parameter" variability="fixed" initial="exact" min="0" max="4" start="1"/>
    <Float64 name="G7.Ka" valueReference="270" description="static exciter gain" causality="parameter" variability="fixed" initial="exact" unit="pu" min="0.0" start="50.0"/>
    <Int32 name="G8.excitationMode" valueReference="271" description="0 fixed, 1 avr, 2 external_vc, 3 external_efd, 4 esac1a (IEEE 421.5 ESAC1A inside the plant) (docs/model.md §D2)" causality="parameter" variability="fixed" initial="exact" min="0" max="4" start="1"/>
    <Float64 name="G8.Ka" valueReference="272" description="static exciter gain" causality="parameter" variability="fixed" initial="exact" unit="pu" min="0.0" start="50.0"/>
    <Int32 name="G9.excitationMode" valueReference="273" description="0 fixed, 1 avr, 2 external_vc, 3 external_efd, 4 esac1a (IEEE 421.5 ESAC1A inside the plant) (docs/model.md §D2)" causality="parameter" variability="fixed" initial="exact" min="0" max="4" start="1"/>
    <Float64 name="G9.Ka" valueReference="274" description="static exciter gain" causality="parameter" variability="fixed" initial="exact" unit="pu" min="0.0" start="50.0"/>
    <Int32 name="G10.excitationMode" valueReference="275" description="0 fixed, 1 avr, 2 external_vc, 3 external_efd, 4 esac1a (IEEE 421.5 ESAC1A inside the plant) (docs/model.md §D2)" causality="parameter" variability="fixed" initial="exact" min="0" max="4" start="1"/>
    <Float64 name="G10.Ka" valueReference="276" description="static exciter gain" causality="parameter" variability="fixed" initial="exact" unit="pu" min="0.0" start="50.0"/>
    <Int32 name="event[1].kind" valueReference="277" description="0 none, 1 bus 3-phase fault, 2 bus 2LG fault, 3 line 3-phase fault, 4 line 2LG fault, 5 line trip, 6 load step" causality="parameter" variability="fixed" initial="exact" min="0" max="6" start="0"/>
    <Float64 name="event[1].time" valueReference="278" description="instant of the event" causality="parameter" variability="fixed" initial="exact" unit="s" start="1.0"/>
    <Int32 name="event[1].bus" valueReference="279" description="bus of a bus fault or load step" causality="parameter" variability="fixed" initial="exact" start="0"/>
    <Int32 name="event[1].from" valueReference="280" description="one end of the line" causality="parameter" variability="fixed" initial="exact" start="0"/>
    <Int32 name="event[1].to" valueReference="281" description="other end of the line" causality="parameter" variability="fixed" initial="exact" start="0"/>
    <Float64 name="event[1].fraction" valueReference="282" description="position along the line from `from` (0..1), or the relative load step" causality="parameter" variability="fixed" initial="exact" start="0.5"/>
    <Float64 name="event[1].clearTime" valueReference="283" description="instant the fault is cleared" causality="parameter" variability="fixed" initial="exact" unit="s" start="1.15"/>
    <Boolean name="event[1].tripLine" valueReference="284" description="clear a line fault by tripping the line (else the fault is removed, the line kept)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Int32 name="event[2].kind" valueReference="285" description="0 none, 1 bus 3-phase fault, 2 bus 2LG fault, 3 line 3-phase fault, 4 line 2LG fault, 5 line trip, 6 load step" causality="parameter" variability="fixed" initial="exact" min="0" max="6" start="0"/>
    <Float64 name="event[2].time" valueReference="286" description="instant of the event" causality="parameter" variability="fixed" initial="exact" unit="s" start="1.0"/>
    <Int32 name="event[2].bus" valueReference="287" description="bus of a bus fault or load step" causality="parameter" variability="fixed" initial="exact" start="0"/>
    <Int32 name="event[2].from" valueReference="288" description="one end of the line" causality="parameter" variability="fixed" initial="exact" start="0"/>
    <Int32 name="event[2].to" valueReference="289" description="other end of the line" causality="parameter" variability="fixed" initial="exact" start="0"/>
    <Float64 name="event[2].fraction" valueReference="290" description="position along the line from `from` (0..1), or the relative load step" causality="parameter" variability="fixed" initial="exact" start="0.5"/>
    <Float64 name="event[2].clearTime" valueReference="291" description="instant the fault is cleared" causality="parameter" variability="fixed" initial="exact" unit="s" start="1.15"/>
    <Boolean name="event[2].tripLine" valueReference="292" description="clear a line fault by tripping the line (else the fault is removed, the line kept)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Int32 name="event[3].kind" valueReference="293" description="0 none, 1 bus 3-phase fault, 2 bus 2LG fault, 3 line 3-phase fault, 4 line 2LG fault, 5 line trip, 6 load step" causality="parameter" variability="fixed" initial="exact" min="0" max="6" start="0"/>
    <Float64 name="event[3].time" valueReference="294" description="instant of the event" causality="parameter" variability="fixed" initial="exact" unit="s" start="1.0"/>
    <Int32 name="event[3].bus" valueReference="295" description="bus of a bus fault or load step" causality="parameter" variability="fixed" initial="exact" start="0"/>
    <Int32 name="event[3].from" valueReference="296" description="one end of the line" causality="parameter" variability="fixed" initial="exact" start="0"/>
    <Int32 name="event[3].to" valueReference="297" description="other end of the line" causality="parameter" variability="fixed" initial="exact" start="0"/>
    <Float64 name="event[3].fraction" valueReference="298" description="position along the line from `from` (0..1), or the relative load step" causality="parameter" variability="fixed" initial="exact" start="0.5"/>
    <Float64 name="event[3].clearTime" valueReference="299" description="instant the fault is cleared" causality="parameter" variability="fixed" initial="exact" unit="s" start="1.15"/>
    <Boolean name="event[3].tripLine" valueReference="300" description="clear a line fault by tripping the line (else the fault is removed, the line kept)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Int32 name="event[4].kind" valueReference="301" description="0 none, 1 bus 3-phase fault, 2 bus 2LG fault, 3 line 3-phase fault, 4 line 2LG fault, 5 line trip, 6 load step" causality="parameter" variability="fixed" initial="exact" min="0" max="6" start="0"/>
    <Float64 name="event[4].time" valueReference="302" description="instant of the event" causality="parameter" variability="fixed" initial="exact" unit="s" start="1.0"/>
    <Int32 name="event[4].bus" valueReference="303" description="bus of a bus fault or load step" causality="parameter" variability="fixed" initial="exact" start="0"/>
    <Int32 name="event[4].from" valueReference="304" description="one end of the line" causality="parameter" variability="fixed" initial="exact" start="0"/>
    <Int32 name="event[4].to" valueReference="305" description="other end of the line" causality="parameter" variability="fixed" initial="exact" start="0"/>
    <Float64 name="event[4].fraction" valueReference="306" description="position along the line from `from` (0..1), or the relative load step" causality="parameter" variability="fixed" initial="exact" start="0.5"/>
    <Float64 name="event[4].clearTime" valueReference="307" description="instant the fault is cleared" causality="parameter" variability="fixed" initial="exact" unit="s" start="1.15"/>
    <Boolean name="event[4].tripLine" valueReference="308" description="clear a line fault by tripping the line (else the fault is removed, the line kept)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="integratorStep" valueReference="309" description="internal step of the implicit trapezoidal integrator" causality="parameter" variability="fixed" initial="exact" unit="s" min="0.000001" max="0.1" start="0.005"/>
    <Float64 name="lossOfSynchronismAngle" valueReference="310" description="angle separation that counts as loss of synchronism" causality="parameter" variability="fixed" initial="exact" unit="deg" min="1.0" start="180.0"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="31" dependencies=""/>
    <Output valueReference="32" dependencies=""/>
    <Output valueReference="33" dependencies=""/>
    <Output valueReference="34" dependencies=""/>
    <Output valueReference="35" dependencies="1 2 3"/>
    <Output valueReference="36" dependencies=""/>
    <Output valueReference="37" dependencies=""/>
    <Output valueReference="38" dependencies=""/>
    <Output valueReference="39" dependencies=""/>
    <Output valueReference="40" dependencies=""/>
    <Output valueReference="41" dependencies=""/>
    <Output valueReference="42" dependencies=""/>
    <Output valueReference="43" dependencies=""/>
    <Output valueReference="44" dependencies=""/>
    <Output valueReference="45" dependencies=""/>
    <Output valueReference="46" dependencies=""/>
    <Output valueReference="47" dependencies=""/>
    <Output valueReference="48" dependencies="4 5 6"/>
    <Output valueReference="49" dependencies=""/>
    <Output valueReference="50" dependencies=""/>
    <Output valueReference="51" dependencies=""/>
    <Output valueReference="52" dependencies=""/>
    <Output valueReference="53" dependencies=""/>
    <Output valueReference="54" dependencies=""/>
    <Output valueReference="55" dependencies=""/>
    <Output valueReference="56" dependencies=""/>
    <Output valueReference="57" dependencies=""/>
    <Output valueReference="58" dependencies=""/>
    <Output valueReference="59" dependencies=""/>
    <Output valueReference="60" dependencies=""/>
    <Output valueReference="61" dependencies="7 8 9"/>
    <Output valueReference="62" dependencies=""/>
    <Output valueReference="63" dependencies=""/>
    <Output valueReference="64" dependencies=""/>
    <Output valueReference="65" dependencies=""/>
    <Output valueReference="66" dependencies=""/>
    <Output valueReference="67" dependencies=""/>
    <Output valueReference="68" dependencies=""/>
    <Output valueReference="69" dependencies=""/>
    <Output valueReference="70" dependencies=""/>
    <Output valueReference="71" dependencies=""/>
    <Output valueReference="72" dependencies=""/>
    <Output valueReference="73" dependencies=""/>
    <Output valueReference="74" dependencies="10 11 12"/>
    <Output valueReference="75" dependencies=""/>
    <Output valueReference="76" dependencies=""/>
    <Output valueReference="77" dependencies=""/>
    <Output valueReference="78" dependencies=""/>
    <Output valueReference="79" dependencies=""/>
    <Output valueReference="80" dependencies=""/>
    <Output valueReference="81" dependencies=""/>
    <Output valueReference="82" dependencies=""/>
    <Output valueReference="83" dependencies=""/>
    <Output valueReference="84" dependencies=""/>
    <Output valueReference="85" dependencies=""/>
    <Output valueReference="86" dependencies=""/>
    <Output valueReference="87" dependencies="13 14 15"/>
    <Output valueReference="88" dependencies=""/>
    <Output valueReference="89" dependencies=""/>
    <Output valueReference="90" dependencies=""/>
    <Output valueReference="91" dependencies=""/>
    <Output valueReference="92" dependencies=""/>
    <Output valueReference="93" dependencies=""/>
    <Output valueReference="94" dependencies=""/>
    <Output valueReference="95" dependencies=""/>
    <Output valueReference="96" dependencies=""/>
    <Output valueReference="97" dependencies=""/>
    <Output valueReference="98" dependencies=""/>
    <Output valueReference="99" dependencies=""/>
    <Output valueReference="100" dependencies="16 17 18"/>
    <Output valueReference="101" dependencies=""/>
    <Output valueReference="102" dependencies=""/>
    <Output valueReference="103" dependencies=""/>
    <Output valueReference="104" dependencies=""/>
    <Output valueReference="105" dependencies=""/>
    <Output valueReference="106" dependencies=""/>
    <Output valueReference="107" dependencies=""/>
    <Output valueReference="108" dependencies=""/>
    <Output valueReference="109" dependencies=""/>
    <Output valueReference="110" dependencies=""/>
    <Output valueReference="111" dependencies=""/>
    <Output valueReference="112" dependencies=""/>
    <Output valueReference="113" dependencies="19 20 21"/>
    <Output valueReference="114" dependencies=""/>
    <Output valueReference="115" dependencies=""/>
    <Output valueReference="116" dependencies=""/>
    <Output valueReference="117" dependencies=""/>
    <Output valueReference="118" dependencies=""/>
    <Output valueReference="119" dependencies=""/>
    <Output valueReference="120" dependencies=""/>
    <Output valueReference="121" dependencies=""/>
    <Output valueReference="122" dependencies=""/>
    <Output valueReference="123" dependencies=""/>
    <Output valueReference="124" dependencies=""/>
    <Output valueReference="125" dependencies=""/>
    <Output valueReference="126" dependencies="22 23 24"/>
    <Output valueReference="127" dependencies=""/>
    <Output valueReference="128" dependencies=""/>
    <Output valueReference="129" dependencies=""/>
    <Output valueReference="130" dependencies=""/>
    <Output valueReference="131" dependencies=""/>
    <Output valueReference="132" dependencies=""/>
    <Output valueReference="133" dependencies=""/>
    <Output valueReference="134" dependencies=""/>
    <Output valueReference="135" dependencies=""/>
    <Output valueReference="136" dependencies=""/>
    <Output valueReference="137" dependencies=""/>
    <Output valueReference="138" dependencies=""/>
    <Output valueReference="139" dependencies="25 26 27"/>
    <Output valueReference="140" dependencies=""/>
    <Output valueReference="141" dependencies=""/>
    <Output valueReference="142" dependencies=""/>
    <Output valueReference="143" dependencies=""/>
    <Output valueReference="144" dependencies=""/>
    <Output valueReference="145" dependencies=""/>
    <Output valueReference="146" dependencies=""/>
    <Output valueReference="147" dependencies=""/>
    <Output valueReference="148" dependencies=""/>
    <Output valueReference="149" dependencies=""/>
    <Output valueReference="150" dependencies=""/>
    <Output valueReference="151" dependencies=""/>
    <Output valueReference="152" dependencies="28 29 30"/>
    <Output valueReference="153" dependencies=""/>
    <Output valueReference="154" dependencies=""/>
    <Output valueReference="155" dependencies=""/>
    <Output valueReference="156" dependencies=""/>
    <Output valueReference="157" dependencies=""/>
    <Output valueReference="158" dependencies=""/>
    <Output valueReference="159" dependencies=""/>
    <Output valueReference="160" dependencies=""/>
    <Output valueReference="161" dependencies=""/>
    <Output valueReference="162" dependencies=""/>
    <Output valueReference="163" dependencies=""/>
    <Output valueReference="164" dependencies=""/>
    <Output valueReference="165" dependencies=""/>
    <Output valueReference="166" dependencies=""/>
    <Output valueReference="167" dependencies=""/>
    <Output valueReference="168" dependencies=""/>
    <Output valueReference="169" dependencies=""/>
    <Output valueReference="170" dependencies=""/>
    <Output valueReference="171" dependencies=""/>
    <Output valueReference="172" dependencies=""/>
    <Output valueReference="173" dependencies=""/>
    <Output valueReference="174" dependencies=""/>
    <Output valueReference="175" dependencies=""/>
    <Output valueReference="176" dependencies=""/>
    <Output valueReference="177" dependencies=""/>
    <Output valueReference="178" dependencies=""/>
    <Output valueReference="179" dependencies=""/>
    <Output valueReference="180" dependencies=""/>
    <Output valueReference="181" dependencies=""/>
    <Output valueReference="182" dependencies=""/>
    <Output valueReference="183" dependencies=""/>
    <Output valueReference="184" dependencies=""/>
    <Output valueReference="185" dependencies=""/>
    <Output valueReference="186" dependencies=""/>
    <Output valueReference="187" dependencies=""/>
    <Output valueReference="188" dependencies=""/>
    <Output valueReference="189" dependencies=""/>
    <Output valueReference="190" dependencies=""/>
    <Output valueReference="191" dependencies=""/>
    <Output valueReference="192" dependencies=""/>
    <Output valueReference="193" dependencies=""/>
    <Output valueReference="194" dependencies=""/>
    <Output valueReference="195" dependencies=""/>
    <Output valueReference="196" dependencies=""/>
    <Output valueReference="197" dependencies=""/>
    <Output valueReference="198" dependencies=""/>
    <Output valueReference="199" dependencies=""/>
    <Output valueReference="200" dependencies=""/>
    <Output valueReference="201" dependencies=""/>
    <Output valueReference="202" dependencies=""/>
    <Output valueReference="203" dependencies=""/>
    <Output valueReference="204" dependencies=""/>
    <Output valueReference="205" dependencies=""/>
    <Output valueReference="206" dependencies=""/>
    <Output valueReference="207" dependencies=""/>
    <Output valueReference="208" dependencies=""/>
    <Output valueReference="209" dependencies=""/>
    <Output valueReference="210" dependencies=""/>
    <Output valueReference="211" dependencies=""/>
    <Output valueReference="212" dependencies=""/>
    <Output valueReference="213" dependencies=""/>
    <Output valueReference="214" dependencies=""/>
    <Output valueReference="215" dependencies=""/>
    <Output valueReference="216" dependencies=""/>
    <Output valueReference="217" dependencies=""/>
    <Output valueReference="218" dependencies=""/>
    <Output valueReference="219" dependencies=""/>
    <Output valueReference="220" dependencies=""/>
    <Output valueReference="221" dependencies=""/>
    <Output valueReference="222" dependencies=""/>
    <Output valueReference="223" dependencies=""/>
    <Output valueReference="224" dependencies=""/>
    <Output valueReference="225" dependencies=""/>
    <Output valueReference="226" dependencies=""/>
    <Output valueReference="227" dependencies=""/>
    <Output valueReference="228" dependencies=""/>
    <Output valueReference="229" dependencies=""/>
    <Output valueReference="230" dependencies=""/>
    <Output valueReference="231" dependencies=""/>
    <Output valueReference="232" dependencies=""/>
    <Output valueReference="233" dependencies=""/>
    <Output valueReference="234" dependencies=""/>
    <Output valueReference="235" dependencies=""/>
    <Output valueReference="236" dependencies=""/>
    <Output valueReference="237" dependencies=""/>
    <Output valueReference="238" dependencies=""/>
    <Output valueReference="239" dependencies=""/>
    <Output valueReference="240" dependencies=""/>
    <Output valueReference="241" dependencies=""/>
    <Output valueReference="242" dependencies=""/>
    <Output valueReference="243" dependencies=""/>
    <Output valueReference="244" dependencies=""/>
    <Output valueReference="245" dependencies=""/>
    <Output valueReference="246" dependencies=""/>
    <Output valueReference="247" dependencies=""/>
    <Output valueReference="248" dependencies=""/>
    <Output valueReference="249" dependencies=""/>
    <Output valueReference="250" dependencies=""/>
    <Output valueReference="251" dependencies=""/>
    <Output valueReference="252" dependencies=""/>
    <Output valueReference="253" dependencies=""/>
    <Output valueReference="254" dependencies=""/>
    <Output valueReference="255" dependencies=""/>
    <Output valueReference="256" dependencies=""/>
    <InitialUnknown valueReference="31"/>
    <InitialUnknown valueReference="32"/>
    <InitialUnknown valueReference="33"/>
    <InitialUnknown valueReference="34"/>
    <InitialUnknown valueReference="35"/>
    <InitialUnknown valueReference="36"/>
    <InitialUnknown valueReference="37"/>
    <InitialUnknown valueReference="38"/>
    <InitialUnknown valueReference="39"/>
    <InitialUnknown valueReference="40"/>
    <InitialUnknown valueReference="41"/>
    <InitialUnknown valueReference="42"/>
    <InitialUnknown valueReference="43"/>
    <InitialUnknown valueReference="44"/>
    <InitialUnknown valueReference="45"/>
    <InitialUnknown valueReference="46"/>
    <InitialUnknown valueReference="47"/>
    <InitialUnknown valueReference="48"/>
    <InitialUnknown valueReference="49"/>
    <InitialUnknown valueReference="50"/>
    <InitialUnknown valueReference="51"/>
    <InitialUnknown valueReference="52"/>
    <InitialUnknown valueReference="53"/>
    <InitialUnknown valueReference="54"/>
    <InitialUnknown valueReference="55"/>
    <InitialUnknown valueReference="56"/>
    <InitialUnknown valueReference="57"/>
    <InitialUnknown valueReference="58"/>
    <InitialUnknown valueReference="59"/>
    <InitialUnknown valueReference="60"/>
    <InitialUnknown valueReference="61"/>
    <InitialUnknown valueReference="62"/>
    <InitialUnknown valueReference="63"/>
    <InitialUnknown valueReference="64"/>
    <InitialUnknown valueReference="65"/>
    <InitialUnknown valueReference="66"/>
    <InitialUnknown valueReference="67"/>
    <InitialUnknown valueReference="68"/>
    <InitialUnknown valueReference="69"/>
    <InitialUnknown valueReference="70"/>
    <InitialUnknown valueReference="71"/>
    <InitialUnknown valueReference="72"/>
    <InitialUnknown valueReference="73"/>
    <InitialUnknown valueReference="74"/>
    <InitialUnknown valueReference="75"/>
    <InitialUnknown valueReference="76"/>
    <InitialUnknown valueReference="77"/>
    <InitialUnknown valueReference="78"/>
    <InitialUnknown valueReference="79"/>
    <InitialUnknown valueReference="80"/>
    <InitialUnknown valueReference="81"/>
    <InitialUnknown valueReference="82"/>
    <InitialUnknown valueReference="83"/>
    <InitialUnknown valueReference="84"/>
    <InitialUnknown valueReference="85"/>
    <InitialUnknown valueReference="86"/>
    <InitialUnknown valueReference="87"/>
    <InitialUnknown valueReference="88"/>
    <InitialUnknown valueReference="89"/>
    <InitialUnknown valueReference="90"/>
    <InitialUnknown valueReference="91"/>
    <InitialUnknown valueReference="92"/>
    <InitialUnknown valueReference="93"/>
    <InitialUnknown valueReference="94"/>
    <InitialUnknown valueReference="95"/>
    <InitialUnknown valueReference="96"/>
    <InitialUnknown valueReference="97"/>
    <InitialUnknown valueReference="98"/>
    <InitialUnknown valueReference="99"/>
    <InitialUnknown valueReference="100"/>
    <InitialUnknown valueReference="101"/>
    <InitialUnknown valueReference="102"/>
    <InitialUnknown valueReference="103"/>
    <InitialUnknown valueReference="104"/>
    <InitialUnknown valueReference="105"/>
    <InitialUnknown valueReference="106"/>
    <InitialUnknown valueReference="107"/>
    <InitialUnknown valueReference="108"/>
    <InitialUnknown valueReference="109"/>
    <InitialUnknown valueReference="110"/>
    <InitialUnknown valueReference="111"/>
    <InitialUnknown valueReference="112"/>
    <InitialUnknown valueReference="113"/>
    <InitialUnknown valueReference="114"/>
    <InitialUnknown valueReference="115"/>
    <InitialUnknown valueReference="116"/>
    <InitialUnknown valueReference="117"/>
    <InitialUnknown valueReference="118"/>
    <InitialUnknown valueReference="119"/>
    <InitialUnknown valueReference="120"/>
    <InitialUnknown valueReference="121"/>
    <InitialUnknown valueReference="122"/>
    <InitialUnknown valueReference="123"/>
    <InitialUnknown valueReference="124"/>
    <InitialUnknown valueReference="125"/>
    <InitialUnknown valueReference="126"/>
    <InitialUnknown valueReference="127"/>
    <InitialUnknown valueReference="128"/>
    <InitialUnknown valueReference="129"/>
    <InitialUnknown valueReference="130"/>
    <InitialUnknown valueReference="131"/>
    <InitialUnknown valueReference="132"/>
    <InitialUnknown valueReference="133"/>
    <InitialUnknown valueReference="134"/>
    <InitialUnknown valueReference="135"/>
    <InitialUnknown valueReference="136"/>
    <InitialUnknown valueReference="137"/>
    <InitialUnknown valueReference="138"/>
    <InitialUnknown valueReference="139"/>
    <InitialUnknown valueReference="140"/>
    <InitialUnknown valueReference="141"/>
    <InitialUnknown valueReference="142"/>
    <InitialUnknown valueReference="143"/>
    <InitialUnknown valueReference="144"/>
    <InitialUnknown valueReference="145"/>
    <InitialUnknown valueReference="146"/>
    <InitialUnknown valueReference="147"/>
    <InitialUnknown valueReference="148"/>
    <InitialUnknown valueReference="149"/>
    <InitialUnknown valueReference="150"/>
    <InitialUnknown valueReference="151"/>
    <InitialUnknown valueReference="152"/>
    <InitialUnknown valueReference="153"/>
    <InitialUnknown valueReference="154"/>
    <InitialUnknown valueReference="155"/>
    <InitialUnknown valueReference="156"/>
    <InitialUnknown valueReference="157"/>
    <InitialUnknown valueReference="158"/>
    <InitialUnknown valueReference="159"/>
    <InitialUnknown valueReference="160"/>
    <InitialUnknown valueReference="161"/>
    <InitialUnknown valueReference="162"/>
    <InitialUnknown valueReference="163"/>
    <InitialUnknown valueReference="164"/>
    <InitialUnknown valueReference="165"/>
    <InitialUnknown valueReference="166"/>
    <InitialUnknown valueReference="167"/>
    <InitialUnknown valueReference="168"/>
    <InitialUnknown valueReference="169"/>
    <InitialUnknown valueReference="170"/>
    <InitialUnknown valueReference="171"/>
    <InitialUnknown valueReference="172"/>
    <InitialUnknown valueReference="173"/>
    <InitialUnknown valueReference="174"/>
    <InitialUnknown valueReference="175"/>
    <InitialUnknown valueReference="176"/>
    <InitialUnknown valueReference="177"/>
    <InitialUnknown valueReference="178"/>
    <InitialUnknown valueReference="179"/>
    <InitialUnknown valueReference="180"/>
    <InitialUnknown valueReference="181"/>
    <InitialUnknown valueReference="182"/>
    <InitialUnknown valueReference="183"/>
    <InitialUnknown valueReference="184"/>
    <InitialUnknown valueReference="185"/>
    <InitialUnknown valueReference="186"/>
    <InitialUnknown valueReference="187"/>
    <InitialUnknown valueReference="188"/>
    <InitialUnknown valueReference="189"/>
    <InitialUnknown valueReference="190"/>
    <InitialUnknown valueReference="191"/>
    <InitialUnknown valueReference="192"/>
    <InitialUnknown valueReference="193"/>
    <InitialUnknown valueReference="194"/>
    <InitialUnknown valueReference="195"/>
    <InitialUnknown valueReference="196"/>
    <InitialUnknown valueReference="197"/>
    <InitialUnknown valueReference="198"/>
    <InitialUnknown valueReference="199"/>
    <InitialUnknown valueReference="200"/>
    <InitialUnknown valueReference="201"/>
    <InitialUnknown valueReference="202"/>
    <InitialUnknown valueReference="203"/>
    <InitialUnknown valueReference="204"/>
    <InitialUnknown valueReference="205"/>
    <InitialUnknown valueReference="206"/>
    <InitialUnknown valueReference="207"/>
    <InitialUnknown valueReference="208"/>
    <InitialUnknown valueReference="209"/>
    <InitialUnknown valueReference="210"/>
    <InitialUnknown valueReference="211"/>
    <InitialUnknown valueReference="212"/>
    <InitialUnknown valueReference="213"/>
    <InitialUnknown valueReference="214"/>
    <InitialUnknown valueReference="215"/>
    <InitialUnknown valueReference="216"/>
    <InitialUnknown valueReference="217"/>
    <InitialUnknown valueReference="218"/>
    <InitialUnknown valueReference="219"/>
    <InitialUnknown valueReference="220"/>
    <InitialUnknown valueReference="221"/>
    <InitialUnknown valueReference="222"/>
    <InitialUnknown valueReference="223"/>
    <InitialUnknown valueReference="224"/>
    <InitialUnknown valueReference="225"/>
    <InitialUnknown valueReference="226"/>
    <InitialUnknown valueReference="227"/>
    <InitialUnknown valueReference="228"/>
    <InitialUnknown valueReference="229"/>
    <InitialUnknown valueReference="230"/>
    <InitialUnknown valueReference="231"/>
    <InitialUnknown valueReference="232"/>
    <InitialUnknown valueReference="233"/>
    <InitialUnknown valueReference="234"/>
    <InitialUnknown valueReference="235"/>
    <InitialUnknown valueReference="236"/>
    <InitialUnknown valueReference="237"/>
    <InitialUnknown valueReference="238"/>
    <InitialUnknown valueReference="239"/>
    <InitialUnknown valueReference="240"/>
    <InitialUnknown valueReference="241"/>
    <InitialUnknown valueReference="242"/>
    <InitialUnknown valueReference="243"/>
    <InitialUnknown valueReference="244"/>
    <InitialUnknown valueReference="245"/>
    <InitialUnknown valueReference="246"/>
    <InitialUnknown valueReference="247"/>
    <InitialUnknown valueReference="248"/>
    <InitialUnknown valueReference="249"/>
    <InitialUnknown valueReference="250"/>
    <InitialUnknown valueReference="251"/>
    <InitialUnknown valueReference="252"/>
    <InitialUnknown valueReference="253"/>
    <InitialUnknown valueReference="254"/>
    <InitialUnknown valueReference="255"/>
    <InitialUnknown valueReference="256"/>
  </ModelStructure>
</fmiModelDescription>
