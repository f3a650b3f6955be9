pub mod description;
pub mod fmi2;
