<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="mobman car plant: car-like (tricycle) mobile manipulator" instantiationToken="{a006a688-a15c-57f0-9c15-cb3bc752fdb6}" description="Reduced nonholonomic dynamics M*(gamma, theta) v_dot + V* = tau of the car-like platform (beyond Papadopoulos &amp; Poulakakis, who plan it but give no dynamics)" generationTool="mobman-fmi3 0.1.0" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="mobman_car_plant" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false"/>
  <UnitDefinitions>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Warnings (fmi3Warning)"/>
    <Category name="logStatusDiscard" description="Discarded calls (fmi3Discard)"/>
    <Category name="logStatusError" description="Errors (fmi3Error); always logged"/>
    <Category name="logStatusFatal" description="Fatal errors (fmi3Fatal); always logged"/>
    <Category name="logFmiCall" description="Every fmi3 call with its arguments"/>
    <Category name="logAll" description="Everything"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="8" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="44" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="m_0" valueReference="0" description="Platform mass" causality="parameter" variability="fixed" initial="exact" start="50" unit="kg" min="0.000001" max="100000"/>
    <Float64 name="m_1" valueReference="1" description="Upper-arm mass" causality="parameter" variability="fixed" initial="exact" start="4" unit="kg" min="0.000001" max="100000"/>
    <Float64 name="m_2" valueReference="2" description="Forearm mass" causality="parameter" variability="fixed" initial="exact" start="3.5" unit="kg" min="0.000001" max="100000"/>
    <Float64 name="J_0" valueReference="3" description="Platform moment of inertia about its centre of mass G" causality="parameter" variability="fixed" initial="exact" start="1.417" unit="kg.m2" min="0.000000001" max="100000"/>
    <Float64 name="J_1" valueReference="4" description="Upper-arm moment of inertia about its centre of mass" causality="parameter" variability="fixed" initial="exact" start="0.03" unit="kg.m2" min="0.000000001" max="100000"/>
    <Float64 name="J_2" valueReference="5" description="Forearm moment of inertia about its centre of mass" causality="parameter" variability="fixed" initial="exact" start="0.036" unit="kg.m2" min="0.000000001" max="100000"/>
    <Float64 name="J_s" valueReference="6" description="Steering fork moment of inertia about the steering axis (&gt; 0)" causality="parameter" variability="fixed" initial="exact" start="0.05" unit="kg.m2" min="0.000000001" max="100000"/>
    <Float64 name="r" valueReference="7" description="Front (driven and steered) wheel radius" causality="parameter" variability="fixed" initial="exact" start="0.1" unit="m" min="0.0001" max="100"/>
    <Float64 name="l" valueReference="8" description="Wheelbase: from F (front wheel, steering axis) back to the rear axle" causality="parameter" variability="fixed" initial="exact" start="0.5" unit="m" min="0.0001" max="100"/>
    <Float64 name="l_G" valueReference="9" description="Distance from the platform&apos;s centre of mass G forward to F" causality="parameter" variability="fixed" initial="exact" start="0.25" unit="m" min="0.0001" max="100"/>
    <Float64 name="l_1" valueReference="10" description="Upper-arm length" causality="parameter" variability="fixed" initial="exact" start="0.3" unit="m" min="0.0001" max="100"/>
    <Float64 name="l_2" valueReference="11" description="Forearm length" causality="parameter" variability="fixed" initial="exact" start="0.35" unit="m" min="0.0001" max="100"/>
    <Float64 name="l_c1" valueReference="12" description="Shoulder to upper-arm centre of mass" causality="parameter" variability="fixed" initial="exact" start="0.15" unit="m" min="0.0001" max="100"/>
    <Float64 name="l_c2" valueReference="13" description="Elbow to forearm centre of mass" causality="parameter" variability="fixed" initial="exact" start="0.175" unit="m" min="0.0001" max="100"/>
    <Float64 name="x_F_start" valueReference="14" description="Start of x_F (at rest)" causality="parameter" variability="fixed" initial="exact" start="0.40029294983601593" unit="m"/>
    <Float64 name="y_F_start" valueReference="15" description="Start of y_F (at rest)" causality="parameter" variability="fixed" initial="exact" start="-0.14889241727506783" unit="m"/>
    <Float64 name="phi_start" valueReference="16" description="Start heading (at rest)" causality="parameter" variability="fixed" initial="exact" start="2.0943951023931953" unit="rad" displayUnit="deg"/>
    <Float64 name="gamma_start" valueReference="17" description="Start steering angle (at rest; continuous, never wrapped)" causality="parameter" variability="fixed" initial="exact" start="-3.141592653589793" unit="rad" displayUnit="deg"/>
    <Float64 name="theta_1_start" valueReference="18" description="Start shoulder angle (at rest)" causality="parameter" variability="fixed" initial="exact" start="-0.4886921905584099" unit="rad" displayUnit="deg"/>
    <Float64 name="theta_2_start" valueReference="19" description="Start elbow angle (at rest)" causality="parameter" variability="fixed" initial="exact" start="-0.3839724354387566" unit="rad" displayUnit="deg"/>
    <Float64 name="max_step" valueReference="20" description="Largest internal integration substep (order-6 Runge-Kutta); a step may take at most 100000 substeps" causality="parameter" variability="fixed" initial="exact" start="0.005" unit="s" min="0.000001"/>
    <Float64 name="tau_w" valueReference="21" description="Front-wheel drive torque, held over the step" causality="input" variability="continuous" start="0" unit="N.m"/>
    <Float64 name="tau_g" valueReference="22" description="Steering torque (platform on fork), held over the step" causality="input" variability="continuous" start="0" unit="N.m"/>
    <Float64 name="tau_1" valueReference="23" description="Shoulder torque, held over the step" causality="input" variability="continuous" start="0" unit="N.m"/>
    <Float64 name="tau_2" valueReference="24" description="Elbow torque, held over the step" causality="input" variability="continuous" start="0" unit="N.m"/>
    <Float64 name="x_E" valueReference="25" description="End effector x" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="y_E" valueReference="26" description="End effector y" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="x_F" valueReference="27" description="Arm base F (front wheel) x" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="y_F" valueReference="28" description="Arm base F (front wheel) y" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="x_E_dot" valueReference="29" description="End effector x velocity" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="y_E_dot" valueReference="30" description="End effector y velocity" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="x_F_dot" valueReference="31" description="Arm base x velocity" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="y_F_dot" valueReference="32" description="Arm base y velocity" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="phi" valueReference="33" description="Platform heading" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="gamma" valueReference="34" description="Steering angle (continuous, never wrapped)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="theta_1" valueReference="35" description="Shoulder angle, from the heading" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="theta_2" valueReference="36" description="Elbow angle" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="phi_dot" valueReference="37" description="Platform rotation rate r omega sin(gamma) / l" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="omega" valueReference="38" description="Front-wheel rate" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="gamma_dot" valueReference="39" description="Steering rate" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="theta_1_dot" valueReference="40" description="Shoulder rate" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="theta_2_dot" valueReference="41" description="Elbow rate" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="kinetic_energy" valueReference="42" description="Kinetic energy 1/2 v^T M* v" causality="output" variability="continuous" initial="calculated" unit="J"/>
    <Float64 name="constraint_residual" valueReference="43" description="Nonholonomic constraint residual: the larger of the two rows of A(q) q_dot" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="25" dependencies=""/>
    <Output valueReference="26" dependencies=""/>
    <Output valueReference="27" dependencies=""/>
    <Output valueReference="28" dependencies=""/>
    <Output valueReference="29" dependencies=""/>
    <Output valueReference="30" dependencies=""/>
    <Output valueReference="31" dependencies=""/>
    <Output valueReference="32" dependencies=""/>
    <Output valueReference="33" dependencies=""/>
    <Output valueReference="34" dependencies=""/>
    <Output valueReference="35" dependencies=""/>
    <Output valueReference="36" dependencies=""/>
    <Output valueReference="37" dependencies=""/>
    <Output valueReference="38" dependencies=""/>
    <Output valueReference="39" dependencies=""/>
    <Output valueReference="40" dependencies=""/>
    <Output valueReference="41" dependencies=""/>
    <Output valueReference="42" dependencies=""/>
    <Output valueReference="43" dependencies=""/>
    <InitialUnknown valueReference="25" dependencies="10 11 14 15 16 18 19"/>
    <InitialUnknown valueReference="26" dependencies="10 11 14 15 16 18 19"/>
    <InitialUnknown valueReference="27" dependencies="14"/>
    <InitialUnknown valueReference="28" dependencies="15"/>
    <InitialUnknown valueReference="29" dependencies=""/>
    <InitialUnknown valueReference="30" dependencies=""/>
    <InitialUnknown valueReference="31" dependencies=""/>
    <InitialUnknown valueReference="32" dependencies=""/>
    <InitialUnknown valueReference="33" dependencies="16"/>
    <InitialUnknown valueReference="34" dependencies="17"/>
    <InitialUnknown valueReference="35" dependencies="18"/>
    <InitialUnknown valueReference="36" dependencies="19"/>
    <InitialUnknown valueReference="37" dependencies=""/>
    <InitialUnknown valueReference="38" dependencies=""/>
    <InitialUnknown valueReference="39" dependencies=""/>
    <InitialUnknown valueReference="40" dependencies=""/>
    <InitialUnknown valueReference="41" dependencies=""/>
    <InitialUnknown valueReference="42" dependencies=""/>
    <InitialUnknown valueReference="43" dependencies=""/>
  </ModelStructure>
</fmiModelDescription>
