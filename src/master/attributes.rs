//! Warnings for attributes that FMI 2.0 does not define on the elements the master reads.
//!
//! The serde parse ([`super::description`]) ignores what it does not know, so that files from
//! real tools load; this scan tells the user what was ignored. Namespaced attributes
//! (`xmlns:*`, `xsi:*`) are standard XML and pass silently, and nothing inside
//! `VendorAnnotations` or `Annotations` is examined: tools may put anything there.

use quick_xml::events::Event;
use quick_xml::Reader;

/// Attributes FMI 2.0 (schema `fmi2*.xsd`) defines, by element.
const KNOWN: &[(&str, &[&str])] = &[
    (
        "fmiModelDescription",
        &[
            "fmiVersion",
            "modelName",
            "guid",
            "description",
            "author",
            "version",
            "copyright",
            "license",
            "generationTool",
            "generationDateAndTime",
            "variableNamingConvention",
            "numberOfEventIndicators",
        ],
    ),
    (
        "CoSimulation",
        &[
            "modelIdentifier",
            "needsExecutionTool",
            "canHandleVariableCommunicationStepSize",
            "canInterpolateInputs",
            "maxOutputDerivativeOrder",
            "canRunAsynchronuously",
            "canBeInstantiatedOnlyOncePerProcess",
            "canNotUseMemoryManagementFunctions",
            "canGetAndSetFMUstate",
            "canSerializeFMUstate",
            "providesDirectionalDerivative",
        ],
    ),
    (
        "ModelExchange",
        &[
            "modelIdentifier",
            "needsExecutionTool",
            "completedIntegratorStepNotNeeded",
            "canBeInstantiatedOnlyOncePerProcess",
            "canNotUseMemoryManagementFunctions",
            "canGetAndSetFMUstate",
            "canSerializeFMUstate",
            "providesDirectionalDerivative",
        ],
    ),
    (
        "ScalarVariable",
        &[
            "name",
            "valueReference",
            "description",
            "causality",
            "variability",
            "initial",
            "canHandleMultipleSetPerTimeInstant",
        ],
    ),
    (
        "Real",
        &[
            "declaredType",
            "quantity",
            "unit",
            "displayUnit",
            "relativeQuantity",
            "min",
            "max",
            "nominal",
            "unbounded",
            "start",
            "derivative",
            "reinit",
        ],
    ),
    (
        "Integer",
        &["declaredType", "quantity", "min", "max", "start"],
    ),
    ("Boolean", &["declaredType", "start"]),
    ("String", &["declaredType", "start"]),
    (
        "Enumeration",
        &["declaredType", "quantity", "min", "max", "start"],
    ),
    ("Unit", &["name"]),
    (
        "BaseUnit",
        &[
            "kg", "m", "s", "A", "K", "mol", "cd", "rad", "factor", "offset",
        ],
    ),
    ("DisplayUnit", &["name", "factor", "offset"]),
    (
        "DefaultExperiment",
        &["startTime", "stopTime", "tolerance", "stepSize"],
    ),
    ("Unknown", &["index", "dependencies", "dependenciesKind"]),
    ("Category", &["name", "description"]),
    ("SimpleType", &["name", "description"]),
    ("Tool", &["name"]),
    ("File", &["name"]),
    ("Item", &["name", "value", "description"]),
];

/// One line per attribute FMI 2.0 does not define on its element, naming the element (with
/// the variable's name inside `ScalarVariable`). Malformed XML yields no warnings: the serde
/// parse reports it.
pub fn unknown_attributes(text: &str) -> Vec<String> {
    let mut reader = Reader::from_str(text);
    let mut warnings = Vec::new();
    let mut annotation_depth = 0usize;
    let mut variable = String::new();
    loop {
        let (e, empty) = match reader.read_event() {
            Ok(Event::Start(e)) => (e, false),
            Ok(Event::Empty(e)) => (e, true),
            Ok(Event::End(e)) => {
                let name = e.local_name().into_inner();
                if name == "VendorAnnotations" || name == "Annotations" {
                    annotation_depth = annotation_depth.saturating_sub(1);
                }
                continue;
            }
            Ok(Event::Eof) | Err(_) => break,
            Ok(_) => continue,
        };
        let local = e.local_name().into_inner().to_string();
        if local == "VendorAnnotations" || local == "Annotations" {
            if !empty {
                annotation_depth += 1;
            }
            continue;
        }
        if annotation_depth > 0 {
            continue;
        }
        let known = KNOWN.iter().find(|(el, _)| *el == local).map(|(_, a)| *a);
        for attr in e.attributes().flatten() {
            let key = attr.key.into_inner().to_string();
            if local == "ScalarVariable" && key == "name" {
                variable = attr.value.to_string();
            }
            if key.contains(':') || key == "xmlns" {
                continue;
            }
            if let Some(known) = known {
                if !known.contains(&key.as_str()) {
                    let at = if matches!(
                        local.as_str(),
                        "ScalarVariable"
                            | "Real"
                            | "Integer"
                            | "Boolean"
                            | "String"
                            | "Enumeration"
                    ) && !variable.is_empty()
                    {
                        format!(" of variable `{variable}`")
                    } else {
                        String::new()
                    };
                    warnings.push(format!(
                        "unknown attribute `{key}` on <{local}>{at} (ignored)"
                    ));
                }
            }
        }
    }
    warnings
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unknown_attributes_are_named_and_standard_ones_pass() {
        let xml = r#"<fmiModelDescription xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" fmiVersion="2.0" guid="g" modelName="m" toolSpecific="1">
  <CoSimulation modelIdentifier="m"/>
  <VendorAnnotations><Tool name="t"><Anything weird="yes"/></Tool></VendorAnnotations>
  <ModelVariables>
    <ScalarVariable name="x" valueReference="0" causality="output" myFlag="3"><Real unit="m" color="red"/></ScalarVariable>
  </ModelVariables>
</fmiModelDescription>"#;
        let w = unknown_attributes(xml);
        assert_eq!(w.len(), 3, "{w:?}");
        assert!(w[0].contains("`toolSpecific` on <fmiModelDescription>"));
        assert!(w[1].contains("`myFlag` on <ScalarVariable> of variable `x`"));
        assert!(w[2].contains("`color` on <Real> of variable `x`"));
    }
}
