//! `package-mobman_car_controller fmu` zips `dist/mobman_car_controller.fmu`; `package-mobman_car_controller xml` writes `modelDescription/mobman_car_controller.xml` (see `mobman_packager::main`).

fn main() {
    let docs = mobman_packager::Docs {
        readme: mobman_car_controller::README,
        reference_csv: include_str!("../../mobman_car_controller_ref.csv"),
        drawing: mobman_packager::CAR_LIKE,
    };
    mobman_packager::main::<mobman_car_controller::CarControllerFmu>(&docs);
}
