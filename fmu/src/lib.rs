//! GearMesh FMU.
