//! `package-mobman_car_controller fmu` zips `dist/mobman_car_controller.fmu`; `package-mobman_car_controller xml` writes `modelDescription/mobman_car_controller.xml` (see `mobman_packager::main`).

mobman_packager::package_main! { mobman_car_controller::CarControllerFmu, mobman_car_controller::README,
include_str!("../../mobman_car_controller_ref.csv"), CAR_LIKE, car_errors }
