//! gearkv library.
