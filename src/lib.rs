pub mod description;
pub mod models;
pub mod physics;
pub mod fmi2;
