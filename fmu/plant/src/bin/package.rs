//! `package-mobman_plant fmu` zips `dist/mobman_plant.fmu`; `package-mobman_plant xml` writes `modelDescription/mobman_plant.xml` (see `mobman_packager::main`).

mobman_packager::package_main! { mobman_plant::Plant, mobman_plant::README,
include_str!("../../mobman_plant_ref.csv"), DIFF_DRIVE }
