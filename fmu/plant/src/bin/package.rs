//! Writes `modelDescription/mobman_plant.xml` and `dist/mobman_plant.fmu` (see `mobman_packager::main`).

fn main() {
    mobman_packager::main::<mobman_plant::Plant>(mobman_plant::README, "libmobman_plant.so");
}
