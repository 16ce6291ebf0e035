//! modelDescription.xml parsing: a rich valid document and broken ones.

use fmi_import::{
    Causality, Error, Initial, ModelDescription, SimpleTypeKind, Variability, VariableKind,
};

/// Uses every FMI 2.0 element and attribute an FMU may carry, plus unknown ones.
const RICH: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<!-- a comment before the root -->
<fmiModelDescription
  xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
  fmiVersion="2.0"
  modelName="GearMesh"
  guid="{01234567-89ab-cdef-0123-456789abcdef}"
  description="Spur gear mesh &amp; contact"
  author="GearMesh team"
  version="0.1.0"
  copyright="(c) 2026"
  license="MIT OR Apache-2.0"
  generationTool="model-description 0.1"
  generationDateAndTime="2026-11-01T12:00:00Z"
  variableNamingConvention="structured"
  numberOfEventIndicators="0"
  someVendorAttribute="ignored">
  <ModelExchange modelIdentifier="GearMeshME" completedIntegratorStepNotNeeded="true"/>
  <CoSimulation
    modelIdentifier="GearMesh"
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="true"
    maxOutputDerivativeOrder="1"
    canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="1"
    providesDirectionalDerivative="0">
    <SourceFiles>
      <File name="gearmesh.c"/>
      <File name="contact.c"/>
    </SourceFiles>
  </CoSimulation>
  <UnitDefinitions>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="kN.m" factor="1000"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="rpm" factor="0.10471975511965977" offset="0"/>
    </Unit>
    <Unit name="degC">
      <BaseUnit K="1" offset="273.15"/>
    </Unit>
    <Unit name="N"/>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Torque" description="a torque">
      <Real quantity="Torque" unit="N.m" displayUnit="kN.m" relativeQuantity="false" min="-1e6" max="1e6" nominal="100" unbounded="false"/>
    </SimpleType>
    <SimpleType name="Count"><Integer quantity="Count" min="0" max="100"/></SimpleType>
    <SimpleType name="Switch"><Boolean/></SimpleType>
    <SimpleType name="Text"><String/></SimpleType>
    <SimpleType name="ContactState">
      <Enumeration quantity="State">
        <Item name="open" value="0" description="teeth apart"/>
        <Item name="single" value="1"/>
        <Item name="double" value="2"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="errors"/>
    <Category name="logAll"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="0.5" tolerance="1e-6" stepSize="1e-4"/>
  <VendorAnnotations>
    <Tool name="ToolA"><anything deep="1"><nested>text</nested></anything></Tool>
    <Tool name="ToolB">free text</Tool>
  </VendorAnnotations>
  <ModelVariables>
    <ScalarVariable name="time" valueReference="0" causality="independent" variability="continuous" description="simulation time">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="tau1" valueReference="1" causality="input" variability="continuous" canHandleMultipleSetPerTimeInstant="true">
      <Real declaredType="Torque" start="0"/>
      <Annotations><Tool name="ToolA"><x/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="mesh_force" valueReference="2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" min="-INF" max="1e+300" nominal="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="contact_state" valueReference="3" causality="output" variability="discrete" initial="calculated">
      <Integer declaredType="Count" min="0" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="on" valueReference="4" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="label" valueReference="5" causality="parameter" variability="tunable">
      <String start="mesh &lt;1&gt;"/>
    </ScalarVariable>
    <ScalarVariable name="state" valueReference="6" causality="local" variability="discrete" initial="approx">
      <Enumeration declaredType="ContactState" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="x" valueReference="7">
      <Real start="-1.5e-3" reinit="false" relativeQuantity="true"/>
    </ScalarVariable>
    <ScalarVariable name="der(x)" valueReference="8" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real derivative="8"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="3" dependencies="2 1" dependenciesKind="dependent fixed"/>
      <Unknown index="4" dependencies=""/>
    </Outputs>
    <Derivatives>
      <Unknown index="9"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="3"/>
      <Unknown index="4"/>
      <Unknown index="9"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
"#;

#[test]
fn rich_model_description() {
    let md = ModelDescription::parse(RICH).unwrap();
    assert_eq!(md.fmi_version, "2.0");
    assert_eq!(md.model_name, "GearMesh");
    assert_eq!(md.guid, "{01234567-89ab-cdef-0123-456789abcdef}");
    assert_eq!(md.description.as_deref(), Some("Spur gear mesh & contact"));
    assert_eq!(md.generation_tool.as_deref(), Some("model-description 0.1"));
    assert_eq!(md.license.as_deref(), Some("MIT OR Apache-2.0"));
    assert_eq!(md.variable_naming_convention, "structured");
    assert_eq!(md.number_of_event_indicators, Some(0));
    assert_eq!(md.model_exchange_identifier.as_deref(), Some("GearMeshME"));

    let cs = &md.co_simulation;
    assert_eq!(cs.model_identifier, "GearMesh");
    assert!(cs.can_handle_variable_communication_step_size);
    assert!(cs.can_interpolate_inputs);
    assert_eq!(cs.max_output_derivative_order, 1);
    assert!(cs.can_not_use_memory_management_functions);
    assert!(cs.can_get_and_set_fmu_state);
    assert!(cs.can_serialize_fmu_state, "xs:boolean \"1\"");
    assert!(!cs.provides_directional_derivative);
    assert!(!cs.needs_execution_tool);
    assert_eq!(cs.source_files, ["gearmesh.c", "contact.c"]);

    assert_eq!(md.unit_definitions.len(), 4);
    let nm = &md.unit_definitions[0];
    assert_eq!(nm.name, "N.m");
    let b = nm.base_unit.unwrap();
    assert_eq!(
        (b.kg, b.m, b.s, b.rad, b.factor, b.offset),
        (1, 2, -2, 0, 1.0, 0.0)
    );
    assert_eq!(nm.display_units[0].name, "kN.m");
    assert_eq!(nm.display_units[0].factor, 1000.0);
    assert_eq!(md.unit_definitions[2].base_unit.unwrap().offset, 273.15);
    assert!(md.unit_definitions[3].base_unit.is_none());

    assert_eq!(md.type_definitions.len(), 5);
    match &md.type_definitions[0].kind {
        SimpleTypeKind::Real {
            unit,
            display_unit,
            min,
            nominal,
            ..
        } => {
            assert_eq!(unit.as_deref(), Some("N.m"));
            assert_eq!(display_unit.as_deref(), Some("kN.m"));
            assert_eq!(*min, Some(-1e6));
            assert_eq!(*nominal, Some(100.0));
        }
        other => panic!("Torque parsed as {other:?}"),
    }
    assert!(matches!(
        md.type_definitions[2].kind,
        SimpleTypeKind::Boolean
    ));
    assert!(matches!(
        md.type_definitions[3].kind,
        SimpleTypeKind::String
    ));
    match &md.type_definitions[4].kind {
        SimpleTypeKind::Enumeration { items, .. } => {
            assert_eq!(items.len(), 3);
            assert_eq!(items[0].description.as_deref(), Some("teeth apart"));
            assert_eq!(items[2].value, 2);
        }
        other => panic!("ContactState parsed as {other:?}"),
    }
    assert_eq!(md.log_categories.len(), 2);
    assert_eq!(md.log_categories[0].description.as_deref(), Some("errors"));
    let de = md.default_experiment.unwrap();
    assert_eq!(
        (de.start_time, de.stop_time, de.tolerance, de.step_size),
        (Some(0.0), Some(0.5), Some(1e-6), Some(1e-4))
    );
    assert_eq!(md.vendor_annotation_tools, ["ToolA", "ToolB"]);

    assert_eq!(md.variables.len(), 9);
    let time = md.variable("time").unwrap();
    assert_eq!(time.causality, Causality::Independent);
    assert_eq!(time.description.as_deref(), Some("simulation time"));
    assert_eq!(time.real_start(), None);

    let tau1 = md.variable("tau1").unwrap();
    assert_eq!(tau1.value_reference, 1);
    assert_eq!(tau1.causality, Causality::Input);
    assert_eq!(tau1.declared_type(), Some("Torque"));
    assert_eq!(tau1.unit(), None);
    assert_eq!(md.unit_of(tau1), Some("N.m"), "unit from the declared type");
    assert_eq!(tau1.can_handle_multiple_set_per_time_instant, Some(true));

    let f = md.variable("mesh_force").unwrap();
    assert_eq!(f.initial, Some(Initial::Calculated));
    match &f.kind {
        VariableKind::Real(r) => {
            assert_eq!(r.unit.as_deref(), Some("N"));
            assert_eq!(r.min, Some(f64::NEG_INFINITY));
            assert_eq!(r.max, Some(1e300));
        }
        other => panic!("{other:?}"),
    }
    let cstate = md.variable("contact_state").unwrap();
    assert_eq!(cstate.variability, Variability::Discrete);
    assert!(
        matches!(&cstate.kind, VariableKind::Integer(i) if i.min == Some(0) && i.max == Some(2))
    );
    assert!(
        matches!(&md.variable("on").unwrap().kind, VariableKind::Boolean(b) if b.start == Some(true))
    );
    assert!(
        matches!(&md.variable("label").unwrap().kind, VariableKind::String(s) if s.start.as_deref() == Some("mesh <1>"))
    );
    let st = md.variable("state").unwrap();
    assert_eq!(st.type_name(), "Enumeration");
    assert_eq!(st.declared_type(), Some("ContactState"));
    let x = md.variable("x").unwrap();
    assert_eq!(x.causality, Causality::Local, "default causality");
    assert_eq!(
        x.variability,
        Variability::Continuous,
        "default variability"
    );
    assert_eq!(x.real_start(), Some(-1.5e-3));
    assert_eq!(
        md.variable("der(x)").unwrap().causality,
        Causality::CalculatedParameter
    );

    assert_eq!(md.vr("contact_state").unwrap(), 3);
    assert_eq!(md.vrs(&["tau1", "mesh_force"]).unwrap(), [1, 2]);
    let outs: Vec<_> = md.outputs().map(|v| v.name.as_str()).collect();
    assert_eq!(outs, ["mesh_force", "contact_state"]);
    let ms = &md.model_structure;
    assert_eq!(ms.outputs[0].dependencies.as_deref(), Some(&[2, 1][..]));
    assert_eq!(
        ms.outputs[0].dependencies_kind.as_ref().unwrap(),
        &["dependent", "fixed"]
    );
    assert_eq!(ms.outputs[1].dependencies.as_deref(), Some(&[][..]));
    assert_eq!(ms.derivatives[0].dependencies, None);
    assert_eq!(ms.initial_unknowns.len(), 3);
}

#[test]
fn minimal_model_description() {
    let md = ModelDescription::parse(
        r#"<fmiModelDescription fmiVersion="2.0" modelName="M" guid="g">
             <CoSimulation modelIdentifier="M"/>
             <ModelVariables/>
             <ModelStructure/>
           </fmiModelDescription>"#,
    )
    .unwrap();
    assert!(md.variables.is_empty());
    assert!(md.default_experiment.is_none());
    assert_eq!(md.variable_naming_convention, "flat");
    assert!(!md.co_simulation.can_get_and_set_fmu_state);
}

#[test]
fn unknown_variable_names_the_variable_and_suggests() {
    let md = ModelDescription::parse(RICH).unwrap();
    let err = md.vr("mesh_forse").unwrap_err();
    assert!(matches!(&err, Error::UnknownVariable { name, .. } if name == "mesh_forse"));
    let msg = err.to_string();
    assert!(
        msg.contains("GearMesh") && msg.contains("\"mesh_forse\""),
        "{msg}"
    );
    assert!(msg.contains("did you mean \"mesh_force\""), "{msg}");
    let msg = md.variable("completely_different").unwrap_err().to_string();
    assert!(!msg.contains("did you mean"), "{msg}");
}

#[test]
fn fmi3_parses_into_the_scalar_view() {
    let xml = r#"<?xml version="1.0"?>
<fmiModelDescription fmiVersion="3.0" modelName="M" instantiationToken="{x}">
  <CoSimulation modelIdentifier="M"/>
  <ModelVariables>
    <Float64 name="x" valueReference="7" causality="output"/>
    <Float32 name="v" valueReference="1" causality="parameter" variability="fixed" start="0.5">
      <Dimension start="2"/>
    </Float32>
  </ModelVariables>
  <ModelStructure><Output valueReference="7" dependencies="1"/></ModelStructure>
</fmiModelDescription>"#;
    let md = ModelDescription::parse(xml).unwrap();
    assert_eq!(md.fmi_version, "3.0");
    assert_eq!(md.guid, "{x}");
    let names: Vec<_> = md.variables.iter().map(|v| v.name.as_str()).collect();
    assert_eq!(names, ["x", "v[1]", "v[2]"]);
    assert_eq!(md.vr("v[2]").unwrap(), 2);
    assert_eq!(md.variable("v[2]").unwrap().real_start(), Some(0.5));
    assert_eq!(
        md.variable("x").unwrap().variability,
        Variability::Continuous
    );
    assert_eq!(
        md.model_structure.outputs[0].dependencies.as_deref(),
        Some(&[2, 3][..])
    );
}

#[test]
fn fmi4_is_rejected() {
    let xml = r#"<fmiModelDescription fmiVersion="4.0" modelName="M" instantiationToken="{x}"/>"#;
    let err = ModelDescription::parse(xml).unwrap_err();
    assert!(
        matches!(&err, Error::UnsupportedVersion { found, .. } if found == "4.0"),
        "{err:?}"
    );
    let msg = err.to_string();
    assert!(
        msg.contains("modelDescription.xml") && msg.contains("2.0 and 3.0"),
        "{msg}"
    );
}

#[test]
fn fmi1_is_rejected() {
    let xml = r#"<fmiModelDescription fmiVersion="1.0" modelName="M" modelIdentifier="M" guid="g" numberOfContinuousStates="0" numberOfEventIndicators="0">
  <ModelVariables><ScalarVariable name="x" valueReference="0"><Real/></ScalarVariable></ModelVariables>
  <Implementation><CoSimulation_StandAlone><Capabilities/></CoSimulation_StandAlone></Implementation>
</fmiModelDescription>"#;
    let err = ModelDescription::parse(xml).unwrap_err();
    assert!(
        matches!(&err, Error::UnsupportedVersion { found, .. } if found == "1.0"),
        "{err:?}"
    );
}

#[test]
fn model_exchange_only_is_rejected() {
    let xml = r#"<fmiModelDescription fmiVersion="2.0" modelName="M" guid="g">
  <ModelExchange modelIdentifier="M"/>
  <ModelVariables/>
  <ModelStructure/>
</fmiModelDescription>"#;
    let err = ModelDescription::parse(xml).unwrap_err();
    assert!(matches!(err, Error::NotCoSimulation { .. }), "{err:?}");
    assert!(err.to_string().contains("model-exchange-only"), "{err}");
}

#[test]
fn malformed_xml_reports_position() {
    let xml = "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"M\" guid=\"g\">\n  <CoSimulation modelIdentifier=\"M\">\n  </Cosimulation>\n</fmiModelDescription>";
    let err = ModelDescription::parse(xml).unwrap_err();
    match &err {
        Error::Xml { line, column, .. } => {
            assert_eq!(*line, 3, "{err}");
            assert!(*column >= 1, "{err}");
        }
        other => panic!("expected an XML error, got {other:?}"),
    }
    assert!(err.to_string().contains("line 3"), "{err}");
}

#[test]
fn bad_attribute_value_reports_position() {
    let xml = "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"M\" guid=\"g\">\n<CoSimulation modelIdentifier=\"M\"/>\n<ModelVariables>\n<ScalarVariable name=\"x\" valueReference=\"minus one\"><Real/></ScalarVariable>\n</ModelVariables>\n</fmiModelDescription>";
    let err = ModelDescription::parse(xml).unwrap_err();
    assert!(matches!(err, Error::Xml { line: 4.., .. }), "{err:?}");
}

#[test]
fn semantic_errors() {
    let wrap = |vars: &str, structure: &str| {
        format!(
            r#"<fmiModelDescription fmiVersion="2.0" modelName="M" guid="g">
  <CoSimulation modelIdentifier="M"/>
  <ModelVariables>{vars}</ModelVariables>
  <ModelStructure>{structure}</ModelStructure>
</fmiModelDescription>"#
        )
    };
    let cases = [
        (
            wrap(
                r#"<ScalarVariable name="a" valueReference="0"><Real/></ScalarVariable><ScalarVariable name="a" valueReference="1"><Real/></ScalarVariable>"#,
                "",
            ),
            "declared twice",
        ),
        (
            wrap(r#"<ScalarVariable name="a" valueReference="0"/>"#, ""),
            "no type element",
        ),
        (
            wrap(
                r#"<ScalarVariable name="a" valueReference="0"><Real/></ScalarVariable>"#,
                r#"<Outputs><Unknown index="2"/></Outputs>"#,
            ),
            "index 2",
        ),
        (
            wrap(
                r#"<ScalarVariable name="a" valueReference="0"><Real/></ScalarVariable>"#,
                r#"<Outputs><Unknown index="1" dependencies="x"/></Outputs>"#,
            ),
            "dependency",
        ),
    ];
    for (xml, expected) in cases {
        let err = ModelDescription::parse(&xml).unwrap_err();
        assert!(
            matches!(err, Error::InvalidModelDescription { .. }),
            "{err:?}"
        );
        assert!(
            err.to_string().contains(expected),
            "{err} should mention {expected}"
        );
    }
}
