//! FMI 2.0 slave layer.
