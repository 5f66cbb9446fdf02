//! `package-mobman_car_plant fmu` zips `dist/mobman_car_plant.fmu`; `package-mobman_car_plant xml` writes `modelDescription/mobman_car_plant.xml` (see `mobman_packager::main`).

fn main() {
    let docs = mobman_packager::Docs {
        readme: mobman_car_plant::README,
        reference_csv: include_str!("../../mobman_car_plant_ref.csv"),
        drawing: mobman_packager::CAR_LIKE,
    };
    mobman_packager::main::<mobman_car_plant::CarPlant>(&docs);
}
