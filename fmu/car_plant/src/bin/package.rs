//! `package-mobman_car_plant fmu` zips `dist/mobman_car_plant.fmu`; `package-mobman_car_plant xml` writes `modelDescription/mobman_car_plant.xml` (see `mobman_packager::main`).

mobman_packager::package_main! { mobman_car_plant::CarPlant, mobman_car_plant::README,
include_str!("../../mobman_car_plant_ref.csv"), CAR_LIKE }
