//! `package-mobman_controller fmu` zips `dist/mobman_controller.fmu`; `package-mobman_controller xml` writes `modelDescription/mobman_controller.xml` (see `mobman_packager::main`).

fn main() {
    let docs = mobman_packager::Docs {
        readme: mobman_controller::README,
        reference_csv: include_str!("../../mobman_controller_ref.csv"),
        drawing: mobman_packager::DIFF_DRIVE,
    };
    mobman_packager::main::<mobman_controller::ControllerFmu>(&docs);
}
