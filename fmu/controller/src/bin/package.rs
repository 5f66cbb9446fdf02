//! `package-mobman_controller fmu` zips `dist/mobman_controller.fmu`; `package-mobman_controller xml` writes `modelDescription/mobman_controller.xml` (see `mobman_packager::main`).

mobman_packager::package_main! { mobman_controller::ControllerFmu, mobman_controller::README,
include_str!("../../mobman_controller_ref.csv"), DIFF_DRIVE, diff_errors }
