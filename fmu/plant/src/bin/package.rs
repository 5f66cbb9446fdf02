//! `package-mobman_plant fmu` zips `dist/mobman_plant.fmu`; `package-mobman_plant xml` writes `modelDescription/mobman_plant.xml` (see `mobman_packager::main`).

fn main() {
    mobman_packager::main::<mobman_plant::Plant>(mobman_plant::README, "libmobman_plant.so");
}
