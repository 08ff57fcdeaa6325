//! SSP reading: an `.ssp` archive, SSP 2.0 namespaces, external `.ssv` files, units with
//! factor and offset, and LinearTransformation on connections.

mod master_support;

use arcc::master::results::Table;
use arcc::master::{self, Options, Wiring};
use master_support::*;
use std::io::Write;

/// SSP 2.0 namespaces, an external .ssv, a LinearTransformation (y -> 2 y + 1) and a unit
/// conversion through the .ssd's own unit definitions are all applied.
#[test]
fn val_ssp2_archive_with_ssv_and_transformation() {
    let d = scratch("ssp2");
    let ssd = r#"<?xml version="1.0" encoding="UTF-8"?>
<SystemStructureDescription xmlns="http://ssp-standard.org/SSP2/SystemStructureDescription" xmlns:ssc="http://ssp-standard.org/SSP2/SystemStructureCommon" version="2.0" name="t">
  <System name="root">
    <Elements>
      <Component name="src" source="resources/mt_gain.fmu">
        <ParameterBindings><ParameterBinding source="resources/src.ssv"/></ParameterBindings>
      </Component>
      <Component name="int" source="resources/mt_integrator.fmu"/>
    </Elements>
    <Connections>
      <Connection startElement="src" startConnector="y" endElement="int" endConnector="u">
        <ssc:LinearTransformation factor="2" offset="1"/>
      </Connection>
    </Connections>
    <Annotations><ssc:Annotation type="com.vendor.other"><Whatever/></ssc:Annotation></Annotations>
  </System>
  <DefaultExperiment startTime="0" stopTime="2"/>
</SystemStructureDescription>
"#;
    let ssv = r#"<?xml version="1.0"?>
<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="src">
  <ssv:Parameters>
    <ssv:Parameter name="k"><ssv:Real value="0"/></ssv:Parameter>
    <ssv:Parameter name="b"><ssv:Real value="1.5"/></ssv:Parameter>
  </ssv:Parameters>
</ssv:ParameterSet>
"#;
    let p = d.join("t.ssp");
    let mut z = zip::ZipWriter::new(std::fs::File::create(&p).unwrap());
    let o = zip::write::SimpleFileOptions::default();
    z.start_file("SystemStructure.ssd", o).unwrap();
    z.write_all(ssd.as_bytes()).unwrap();
    z.start_file("resources/src.ssv", o).unwrap();
    z.write_all(ssv.as_bytes()).unwrap();
    for id in ["mt_gain", "mt_integrator"] {
        z.start_file(format!("resources/{id}.fmu"), o).unwrap();
        z.write_all(&std::fs::read(fmu(id)).unwrap()).unwrap();
    }
    z.finish().unwrap();
    let w = Wiring::load(&p, &[]).unwrap();
    assert_eq!(w.parameters.len(), 2);
    let mut t = Table::default();
    let opts = Options {
        step_s: Some(0.5),
        ..Options::default()
    };
    let s = master::run(&w, &opts, &mut t).unwrap();
    assert_eq!(s.steps, 4);
    let x = t.names.iter().position(|n| n == "int.x").unwrap();
    // u = 2 * 1.5 + 1 = 4, so x(2) = 8; exact arithmetic.
    assert_eq!(t.rows.last().unwrap()[x], 8.0);
}

/// A unit with factor and offset: a source in degC-like units (K with offset 273.15) feeding
/// an input in K converts as SSP and FMI define it (SI = factor x + offset).
#[test]
fn val_unit_factor_and_offset_convert() {
    let d = scratch("units");
    // mt_gain is dimensionless, so it has no UnitDefinitions of its own: add them.
    let xml_src = xml("mt_gain").replace(
        "<LogCategories>",
        "<UnitDefinitions>\n    <Unit name=\"degC\"><BaseUnit K=\"1\" offset=\"273.15\"/></Unit>\n    <Unit name=\"mK\"><BaseUnit K=\"1\" factor=\"0.001\"/></Unit></UnitDefinitions>\n  <LogCategories>",
    );
    let src = xml_src.replace(
        r#"name="y" valueReference="3" description="Output k u + b" causality="output" variability="continuous" initial="calculated"><Real/>"#,
        r#"name="y" valueReference="3" description="Output k u + b" causality="output" variability="continuous" initial="calculated"><Real unit="degC"/>"#,
    );
    assert_ne!(src, xml_src, "the test's XML edit must apply");
    let dst = xml_src.replace(
        r#"name="u" valueReference="0" description="Input" causality="input" variability="continuous"><Real start="0"/>"#,
        r#"name="u" valueReference="0" description="Input" causality="input" variability="continuous"><Real unit="mK" start="0"/>"#,
    );
    assert_ne!(dst, xml_src, "the test's XML edit must apply");
    let lib = library("mt_gain");
    arcc::packaging::write_fmu(&d.join("src.fmu"), "mt_gain", src.as_bytes(), &lib, None).unwrap();
    arcc::packaging::write_fmu(&d.join("dst.fmu"), "mt_gain", dst.as_bytes(), &lib, None).unwrap();
    let ssd = write_ssd(
        &d,
        &[
            Comp("a", d.join("src.fmu"), &[("k", 0.0), ("b", 25.0)]),
            Comp("b", d.join("dst.fmu"), &[]),
        ],
        &[("a.y", "b.u")],
        0.1,
        0.1,
    );
    let w = Wiring::load(&ssd, &[]).unwrap();
    let mut t = Table::default();
    master::run(&w, &Options::default(), &mut t).unwrap();
    let y = t.names.iter().position(|n| n == "b.y").unwrap();
    // 25 degC = 298.15 K = 298150 mK; b has k = 1, b = 0, so b.y = b.u. Rounding: 1e-9.
    assert!((t.rows[0][y] - 298_150.0).abs() < 1e-9, "{}", t.rows[0][y]);
}
