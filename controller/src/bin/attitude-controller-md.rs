//! Print the AttitudeController modelDescription.xml on stdout (used by controller/build.sh).
fn main() {
    print!("{}", attitude_controller::model_description());
}
