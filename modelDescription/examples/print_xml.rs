//! Prints GearMesh's modelDescription.xml.
fn main() {
    print!(
        "{}",
        model_description::write_model_description(&model_description::gearmesh::TABLE).unwrap()
    );
}
