//! Prints GearMesh's modelDescription.xml (FMI 2.0; `--fmi3` for the FMI 3.0 one).
fn main() {
    let table = &model_description::gearmesh::TABLE;
    let xml = if std::env::args().any(|a| a == "--fmi3") {
        model_description::write_model_description3(table)
    } else {
        model_description::write_model_description(table)
    };
    print!("{}", xml.unwrap());
}
