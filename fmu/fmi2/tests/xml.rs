//! The generated model description and GUID, on a small model of this test's own.

use mobman_fmi::{variables, Deps, Logger, Model, ModelInfo, Values, Variable};
use mobman_fmi2::model_description;
use serde::{Deserialize, Serialize};

variables! {
    pub enum Vr = 0, pub const ROWS {
        gain = parameter(2.0, "1/s", "A gain"),
        angle = input(0.0, "rad", "An angle"),
        out = output("rad/s", "gain * angle", Deps::On(&[Vr::angle as u32]), Deps::On(&[Vr::gain as u32, Vr::angle as u32])),
    }
}

static INFO: ModelInfo = ModelInfo {
    model_identifier: "toy",
    model_name: "toy",
    description: "a < b & \"quoted\"",
    default_experiment: (0.0, 1.0, 0.1),
};

#[derive(Clone, Default, Serialize, Deserialize)]
struct Toy;

impl Model for Toy {
    const INFO: &'static ModelInfo = &INFO;
    fn variables() -> &'static [Variable] {
        ROWS
    }
    fn initialize(&mut self, v: &mut Values, t: f64, l: &mut Logger) -> mobman_fmi::Result {
        self.update_outputs(v, t, l)
    }
    fn update_outputs(&mut self, v: &mut Values, _: f64, _: &mut Logger) -> mobman_fmi::Result {
        v.set_real(Vr::out, v.real(Vr::gain) * v.real(Vr::angle));
        Ok(())
    }
    fn do_step(&mut self, _: &mut Values, _: f64, _: f64, _: &mut Logger) -> mobman_fmi::Result {
        Ok(())
    }
}

#[derive(Clone, Default, Serialize, Deserialize)]
struct Toy2;

variables! {
    pub enum Vr2 = 0, pub const ROWS2 {
        gain = parameter(2.0, "1/s", "A gain"),
        angle = input(0.0, "m", "Not an angle any more"),
        out = output("rad/s", "gain * angle", Deps::None, Deps::None),
    }
}

impl Model for Toy2 {
    const INFO: &'static ModelInfo = &INFO;
    fn variables() -> &'static [Variable] {
        ROWS2
    }
    fn initialize(&mut self, _: &mut Values, _: f64, _: &mut Logger) -> mobman_fmi::Result {
        Ok(())
    }
    fn update_outputs(&mut self, _: &mut Values, _: f64, _: &mut Logger) -> mobman_fmi::Result {
        Ok(())
    }
    fn do_step(&mut self, _: &mut Values, _: f64, _: f64, _: &mut Logger) -> mobman_fmi::Result {
        Ok(())
    }
}

#[test]
fn the_xml_carries_units_dependencies_and_escapes() {
    let xml = model_description::<Toy>();
    assert!(
        xml.contains(r#"<Unit name="rad">"#)
            && xml.contains(r#"<DisplayUnit name="deg" factor="57.29577951308232"/>"#)
    );
    // Units through type definitions (fmi-sim reads them only there), the variable naming its
    // type.
    assert!(
        xml.contains(
            "<SimpleType name=\"AngularVelocity\">\n      \
             <Real quantity=\"AngularVelocity\" unit=\"rad/s\" displayUnit=\"deg/s\"/>"
        ),
        "{xml}"
    );
    let variables = &xml[xml.find("<ModelVariables>").unwrap()..];
    assert!(variables.contains(r#"declaredType="AngularVelocity""#));
    assert!(!variables.contains("unit="), "{variables}");
    assert!(xml.contains(r#"<BaseUnit s="-1"/>"#));
    assert!(xml.contains(r#"description="a &lt; b &amp; &quot;quoted&quot;""#));
    // Outputs depend on the input (1-based index 2); initially on the gain too.
    let outputs = &xml[xml.find("<Outputs>").unwrap()..xml.find("</Outputs>").unwrap()];
    assert!(
        outputs.contains(r#"<Unknown index="3" dependencies="2"/>"#),
        "{outputs}"
    );
    let initial = &xml[xml.find("<InitialUnknowns>").unwrap()..];
    assert!(initial.contains(r#"<Unknown index="3" dependencies="1 2"/>"#));
    assert!(xml.contains(r#"canNotUseMemoryManagementFunctions="true""#));
    assert!(xml.contains(r#"<DefaultExperiment startTime="0" stopTime="1" stepSize="0.1"/>"#));
    assert!(xml.contains(r#"<Category name="logFmiCall""#));
}

#[test]
fn the_guid_is_stable_and_changes_with_the_interface() {
    let (a, b) = (mobman_fmi2::guid::<Toy>(), mobman_fmi2::guid::<Toy>());
    assert_eq!(a, b);
    assert!(
        a.starts_with('{') && a.ends_with('}') && a.len() == 38,
        "{a}"
    );
    assert_ne!(
        a,
        mobman_fmi2::guid::<Toy2>(),
        "a changed unit must change the GUID"
    );
}

#[test]
fn resource_locations_are_decoded() {
    use mobman_fmi::uri::resource_path;
    use std::path::PathBuf;
    let decoded = |uri: &str| resource_path(uri).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(
        decoded("file:///tmp/a%20b/res"),
        PathBuf::from("/tmp/a b/res")
    );
    assert_eq!(decoded("file:/tmp/x"), PathBuf::from("/tmp/x"));
    assert_eq!(decoded("file://localhost/tmp/x"), PathBuf::from("/tmp/x"));
    assert_eq!(decoded("FILE://LocalHost/tmp/x/"), PathBuf::from("/tmp/x/"));
    // A query or a fragment is not part of the path; an escaped `#` is.
    assert_eq!(decoded("file:///tmp/x?y#z"), PathBuf::from("/tmp/x"));
    assert_eq!(decoded("file:///tmp/%23x%3F"), PathBuf::from("/tmp/#x?"));
    assert_eq!(
        decoded("file:///tmp/%C3%A9t%C3%A9"),
        PathBuf::from("/tmp/été")
    );
    for bad in [
        "http://example.org/x",
        "not a uri",
        "file:",
        "file://",
        "file://other.host/tmp/x",
        "file:relative/x",
        "",
    ] {
        assert!(resource_path(bad).is_err(), "{bad:?} was accepted");
    }
}

#[test]
fn a_directory_uri_decodes_to_its_directory() {
    use mobman_fmi::uri::{directory_uri, resource_path};
    use std::path::Path;
    for dir in ["/tmp", "/tmp/a b/c", "/tmp/100%/#1?x", "/tmp/été/ü", "/"] {
        let uri = directory_uri(Path::new(dir));
        assert!(uri.starts_with("file:///") && uri.ends_with('/'), "{uri}");
        assert!(!uri[7..].contains(['#', '?', ' ']), "{uri}");
        assert!(uri.is_ascii(), "{uri}");
        let back = resource_path(&uri).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(back, Path::new(dir).join(""), "{uri}");
    }
    assert_eq!(directory_uri(Path::new("/tmp/a b")), "file:///tmp/a%20b/");
    assert_eq!(directory_uri(Path::new("/")), "file:///");
}

#[test]
fn windows_paths_come_from_drive_letters_and_hosts() {
    use mobman_fmi::uri::windows_path;
    let win = |host, path| windows_path(host, path);
    assert_eq!(win(None, "/C:/dir/res").as_deref(), Some("C:\\dir\\res"));
    assert_eq!(win(None, "C:/dir").as_deref(), Some("C:\\dir"));
    assert_eq!(win(None, "/z|/a b/").as_deref(), Some("z:\\a b\\"));
    assert_eq!(win(None, "/C:").as_deref(), Some("C:\\"));
    assert_eq!(
        win(Some("server"), "/share/res").as_deref(),
        Some("\\\\server\\share\\res")
    );
    for no_file in ["/tmp/x", "/", "/CC:/x", "/C:x", "/1:/x"] {
        assert_eq!(win(None, no_file), None, "{no_file}");
    }
}
