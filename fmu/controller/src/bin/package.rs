//! `package-mobman_controller fmu` zips `dist/mobman_controller.fmu`; `package-mobman_controller xml` writes `modelDescription/mobman_controller.xml` (see `mobman_packager::main`).

fn main() {
    mobman_packager::main::<mobman_controller::ControllerFmu>(
        mobman_controller::README,
        "libmobman_controller.so",
    );
}
