//! The FMI 3.0 model description's reader against small hand-written descriptions.

use super::super::description::parse;
use super::*;

const XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="g" instantiationToken="{tok}" vendor="x">
  <CoSimulation modelIdentifier="g" canGetAndSetFMUState="true"
canHandleVariableCommunicationStepSize="true" hasEventMode="false"/>
  <UnitDefinitions>
<Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
<Unit name="kN"><BaseUnit kg="1" m="1" s="-2" factor="1000"/></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
<EnumerationType name="E"><Item name="a" value="1"/></EnumerationType>
<Float64Type name="Force" quantity="Force" unit="kN"/>
  </TypeDefinitions>
  <DefaultExperiment stopTime="2" stepSize="0.5"/>
  <ModelVariables>
<Float64 name="time" valueReference="0" causality="independent"/>
<Float64 name="u" valueReference="1" causality="input" start="0" declaredType="Force"/>
<Float32 name="f32" valueReference="2" causality="input" start="0"/>
<Float64 name="y" valueReference="3" causality="output" unit="N"/>
<Int32 name="n" valueReference="4" causality="output"/>
<Boolean name="on" valueReference="5" causality="input" start="false"/>
<Float64 name="v" valueReference="6" causality="output">
  <Dimension start="3"/>
</Float64>
<Int64 name="p" valueReference="7" causality="structuralParameter" variability="fixed" start="3"/>
  </ModelVariables>
  <ModelStructure>
<Output valueReference="3" dependencies="1 2"/>
<Output valueReference="4" dependencies=""/>
<Output valueReference="6"/>
<InitialUnknown valueReference="3"/>
  </ModelStructure>
</fmiModelDescription>"#;

#[test]
fn fmi3_description_reads_types_units_and_dependencies() {
    let md = parse(XML, Path::new("g.xml")).unwrap();
    assert_eq!(md.version, FmiVersion::V3);
    assert_eq!(md.guid, "{tok}");
    assert_eq!(md.model_identifier, "g");
    assert!(md.can_get_and_set_fmu_state && md.can_handle_variable_step);
    assert_eq!(md.default_experiment.step_size_s, Some(0.5));
    let names: Vec<&str> = md.variables.iter().map(|v| v.name.as_str()).collect();
    assert_eq!(names, ["time", "u", "y", "n", "on"]);
    let (u, uv) = md.variable("u").unwrap();
    assert_eq!((u, uv.kind, uv.type_name), (1, VarKind::Real, "Float64"));
    // The unit of `u` comes from its declared type, and kN's base is 1000 N.
    assert_eq!(uv.unit.as_deref(), Some("kN"));
    assert_eq!(md.base_unit("kN").unwrap().factor, 1000.0);
    assert_eq!(
        md.base_unit("N").unwrap().exponents,
        [1, 1, -2, 0, 0, 0, 0, 0]
    );
    assert_eq!(md.variable("n").unwrap().1.kind, VarKind::Integer);
    assert_eq!(md.variable("n").unwrap().1.variability, "discrete");
    assert_eq!(md.variable("on").unwrap().1.kind, VarKind::Boolean);
    // y depends on u (vr 1); the dependency on the Float32 (vr 2) is not connectable.
    assert_eq!(md.output_dependencies(2), Some(Some(&[1][..])));
    assert_eq!(md.output_dependencies(3), Some(Some(&[][..])));
    // The array output is left out, so its <Output> is too.
    assert_eq!(md.outputs.len(), 2);
}

#[test]
fn fmi3_unsupported_variables_are_listed_with_their_reason() {
    let md = parse(XML, Path::new("g.xml")).unwrap();
    let why: Vec<(&str, &str)> = md
        .unsupported
        .iter()
        .map(|u| (u.name.as_str(), u.reason.as_str()))
        .collect();
    assert_eq!(why.len(), 3, "{why:?}");
    assert!(
        md.why_missing("f32").contains("Float32 (FMI 3.0)"),
        "{why:?}"
    );
    assert!(md.why_missing("v").contains("Float64 array"), "{why:?}");
    assert!(
        md.why_missing("p").contains("structural parameter"),
        "{why:?}"
    );
    assert_eq!(md.why_missing("nothing"), "");
}

#[test]
fn fmi3_output_without_dependencies_depends_on_every_input() {
    let md = parse(
        &XML.replace(r#"dependencies="1 2""#, ""),
        Path::new("g.xml"),
    )
    .unwrap();
    assert_eq!(md.output_dependencies(2), Some(None));
}

#[test]
fn fmi3_errors_name_the_file_and_the_reason() {
    let cases = [
        (
            r#"instantiationToken="{tok}""#,
            "",
            "g.xml: malformed XML: no instantiationToken attribute",
        ),
        (
            r#"valueReference="4""#,
            r#"valueReference="-4""#,
            "variable `n`: valueReference `-4` is not an unsigned integer",
        ),
        (
            "fmiVersion=\"3.0\"",
            "fmiVersion=\"4.0\"",
            "fmiVersion 4.0: only FMI 2.0 and FMI 3.0",
        ),
        ("<CoSimulation", "<ModelExchange", "not a co-simulation FMU"),
    ];
    for (from, to, reason) in cases {
        let e = parse(&XML.replace(from, to), Path::new("g.xml")).unwrap_err();
        assert!(e.to_string().contains(reason), "{e}");
    }
}
