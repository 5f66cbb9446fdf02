//! Writes `modelDescription/mobman_controller.xml` and `dist/mobman_controller.fmu` (see `mobman_packager::main`).

fn main() {
    mobman_packager::main::<mobman_controller::ControllerFmu>(
        mobman_controller::README,
        "libmobman_controller.so",
    );
}
