//! `package-mobman_plant fmu` zips `dist/mobman_plant.fmu`; `package-mobman_plant xml` writes `modelDescription/mobman_plant.xml` (see `mobman_packager::main`).

fn main() {
    let docs = mobman_packager::Docs {
        readme: mobman_plant::README,
        reference_csv: include_str!("../../mobman_plant_ref.csv"),
        drawing: mobman_packager::DIFF_DRIVE,
    };
    mobman_packager::main::<mobman_plant::Plant>(&docs);
}
