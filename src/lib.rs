pub mod description;
pub mod fmi2;
pub mod models;
pub mod packaging;
pub mod physics;
