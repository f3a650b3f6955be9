pub mod control;
pub mod description;
pub mod fmi2;
pub mod master;
pub mod models;
pub mod packaging;
pub mod physics;
pub mod study;
