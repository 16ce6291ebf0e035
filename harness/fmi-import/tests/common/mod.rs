//! Test helpers: build FMU archives in temporary directories, compile fixture binaries.
#![allow(dead_code)]

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

use zip::write::SimpleFileOptions;

pub const DUMMY_GUID: &str = "{8c4e810f-3df3-4a00-8276-176fa3c9f000}";

pub const DUMMY_MD: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Dummy" guid="{8c4e810f-3df3-4a00-8276-176fa3c9f000}"
    variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Dummy" canHandleVariableCommunicationStepSize="true"
      canGetAndSetFMUstate="true" canSerializeFMUstate="true"/>
  <LogCategories>
    <Category name="logAll"/>
    <Category name="logStatusError"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="u" valueReference="0" causality="input" variability="continuous"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="y" valueReference="1" causality="output" variability="continuous" initial="exact"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="steps" valueReference="2" causality="output" variability="discrete" initial="exact"><Integer start="0"/></ScalarVariable>
    <ScalarVariable name="fail" valueReference="3" causality="input" variability="discrete"><Boolean start="false"/></ScalarVariable>
    <ScalarVariable name="k" valueReference="4" causality="parameter" variability="fixed"><Real start="1"/></ScalarVariable>
    <ScalarVariable name="label" valueReference="5" causality="parameter" variability="fixed"><String start="none"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs><Unknown index="2"/><Unknown index="3"/></Outputs>
  </ModelStructure>
</fmiModelDescription>
"#;

/// A C compiler: $CC or `cc`.
fn cc() -> String {
    std::env::var("CC").unwrap_or_else(|_| "cc".to_string())
}

/// Compiles C source text into a shared library at `out`.
pub fn compile_so(source: &str, out: &Path) {
    let src = out.with_extension("c");
    std::fs::write(&src, source).unwrap();
    let status = Command::new(cc())
        .args(["-shared", "-fPIC", "-O2", "-std=c99", "-o"])
        .arg(out)
        .arg(&src)
        .status()
        .expect("running the C compiler");
    assert!(status.success(), "compiling {}", src.display());
}

pub fn dummy_source() -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/dummy_fmu.c");
    std::fs::read_to_string(path).unwrap()
}

/// Writes a zip at `dir/name` with the given (entry name, contents).
pub fn zip_fmu(dir: &Path, name: &str, entries: &[(&str, &[u8])]) -> PathBuf {
    let path = dir.join(name);
    let mut zip = zip::ZipWriter::new(std::fs::File::create(&path).unwrap());
    let opts = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    for (entry, data) in entries {
        zip.start_file(*entry, opts).unwrap();
        zip.write_all(data).unwrap();
    }
    zip.finish().unwrap();
    path
}

/// The dummy FMU built into `dir`: returns the archive's path.
pub fn dummy_fmu(dir: &Path) -> PathBuf {
    dummy_fmu_with(dir, DUMMY_MD)
}

pub fn dummy_fmu_with(dir: &Path, md: &str) -> PathBuf {
    let so = dir.join("Dummy.so");
    compile_so(&dummy_source(), &so);
    let binary = std::fs::read(&so).unwrap();
    zip_fmu(
        dir,
        "Dummy.fmu",
        &[
            ("modelDescription.xml", md.as_bytes()),
            ("binaries/linux64/Dummy.so", &binary),
            ("resources/data.txt", b"resource"),
        ],
    )
}

pub const DUMMY3_TOKEN: &str = "{3c2a1b00-0000-4000-8000-00000000f3f3}";

/// The FMI 3.0 dummy's model description (tests/fixtures/dummy_fmu3.c).
pub const DUMMY3_MD: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Dummy3"
    instantiationToken="{3c2a1b00-0000-4000-8000-00000000f3f3}" description="FMI 3.0 test FMU"
    generationTool="hand" variableNamingConvention="structured" someVendorAttribute="x">
  <CoSimulation modelIdentifier="Dummy3" canHandleVariableCommunicationStepSize="true"
      canGetAndSetFMUState="true" canSerializeFMUState="true" maxOutputDerivativeOrder="0"
      providesIntermediateUpdate="false" hasEventMode="false"/>
  <UnitDefinitions>
    <Unit name="m"><BaseUnit m="1"/><DisplayUnit name="mm" factor="0.001" inverse="false"/></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="Length" unit="m" min="0"/>
    <Int64Type name="Wide" max="9000000000"/>
    <EnumerationType name="Mode"><Item name="off" value="0"/><Item name="on" value="1"/></EnumerationType>
    <ClockType name="Tick"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logAll"/>
    <Category name="logStatusError"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>
    <Float64 name="u" valueReference="1" causality="input" start="0"/>
    <Float64 name="y" valueReference="2" causality="output" declaredType="Length" initial="exact" start="0">
      <Alias name="y_alias"/>
    </Float64>
    <UInt64 name="n" valueReference="3" causality="structuralParameter" variability="fixed" start="3"/>
    <Float64 name="a" valueReference="4" causality="parameter" variability="tunable" start="1 2 3">
      <Dimension valueReference="3"/>
    </Float64>
    <Boolean name="on" valueReference="5" causality="parameter" variability="fixed" start="true"/>
    <Int64 name="big" valueReference="6" causality="output" start="0"/>
    <String name="s" valueReference="7" causality="parameter" variability="fixed"><Start value="hello"/></String>
    <Int32 name="m" valueReference="8" causality="output">
      <Dimension start="2"/>
      <Dimension valueReference="3"/>
    </Int32>
    <Binary name="blob" valueReference="9" causality="local"/>
    <UInt8 name="level" valueReference="10" causality="parameter" variability="tunable" start="5"/>
    <Int64 name="wide" valueReference="11" causality="local" max="9000000000"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="2" dependencies="1 4" dependenciesKind="dependent constant"/>
    <Output valueReference="6" dependencies=""/>
    <Output valueReference="8" dependencies="3"/>
    <InitialUnknown valueReference="2" dependencies="9"/>
  </ModelStructure>
</fmiModelDescription>
"#;

pub fn dummy3_source() -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/dummy_fmu3.c");
    std::fs::read_to_string(path).unwrap()
}

/// The FMI 3.0 dummy FMU built into `dir` with model description `md`, its binary at
/// `binaries/<platform>/Dummy3.so`.
pub fn dummy3_fmu_with(dir: &Path, md: &str, platform: &str) -> PathBuf {
    let so = dir.join("Dummy3.so");
    if !so.exists() {
        compile_so(&dummy3_source(), &so);
    }
    let binary = std::fs::read(&so).unwrap();
    let entry = format!("binaries/{platform}/Dummy3.so");
    zip_fmu(
        dir,
        "Dummy3.fmu",
        &[
            ("modelDescription.xml", md.as_bytes()),
            (entry.as_str(), &binary),
            ("resources/data.txt", b"resource"),
        ],
    )
}

pub fn dummy3_fmu(dir: &Path) -> PathBuf {
    dummy3_fmu_with(dir, DUMMY3_MD, "x86_64-linux")
}
