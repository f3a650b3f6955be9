//! The one catalogue of units and display units the models pick from, so
//! that "m/s" or "N.m" is defined once (SI exponents, display factors)
//! instead of once per model.
//!
//! A model lists the units it uses, in the order its XML lists them, and the
//! display units it offers; a model offers only what it names, so that
//! adding a unit here changes no model's XML.

use super::Unit;
use std::f64::consts::PI;

/// Every unit: name and the exponents of kg, m, s, rad.
const UNITS: &[(&str, [i32; 4])] = &[
    ("1", [0, 0, 0, 0]),
    ("m", [0, 1, 0, 0]),
    ("s", [0, 0, 1, 0]),
    ("kg", [1, 0, 0, 0]),
    ("m/s", [0, 1, -1, 0]),
    ("m/s2", [0, 1, -2, 0]),
    ("rad", [0, 0, 0, 1]),
    ("rad/s", [0, 0, -1, 1]),
    ("rad/s2", [0, 0, -2, 1]),
    ("N", [1, 1, -2, 0]),
    ("N.m", [1, 2, -2, 0]),
    ("N/m", [1, 0, -2, 0]),
    ("N.s/m", [1, 0, -1, 0]),
    ("kg.m2", [1, 2, 0, 0]),
    ("J", [1, 2, -2, 0]),
    ("rad.s/m", [0, -1, 1, 1]),
    ("s2/m", [0, -1, 2, 0]),
    ("1/s", [0, 0, -1, 0]),
];

/// Every display unit: (name, unit it displays, factor), with
/// value_display = factor * value.
fn display_units() -> [(&'static str, &'static str, f64); 5] {
    let deg = 180.0 / PI;
    [
        ("km/h", "m/s", 3.6),
        ("deg", "rad", deg),
        ("deg/s", "rad/s", deg),
        ("deg/s2", "rad/s2", deg),
        ("rpm", "rad/s", 60.0 / (2.0 * PI)),
    ]
}

/// The catalogue's units of `names`, in that order, each with those of
/// `displays` that display it. A name the catalogue does not know is left
/// out, so that the variables using it fail the description validator
/// ("unit ... is not in the unit table") instead of a panic in a model's
/// static table; `unknown` reports such names for the models' tests.
pub fn pick(names: &[&str], displays: &[&str]) -> Vec<Unit> {
    let all = display_units();
    names
        .iter()
        .filter_map(|n| UNITS.iter().find(|(u, _)| u == n))
        .map(|(name, [kg, m, s, rad])| {
            let mut u = Unit::new(name, *kg, *m, *s, *rad);
            for (d, of, factor) in &all {
                if of == name && displays.contains(d) {
                    u = u.with_display(d, *factor);
                }
            }
            u
        })
        .collect()
}

/// The names among `names` and `displays` that the catalogue does not
/// define (empty when a model's unit list is fine).
pub fn unknown(names: &[&str], displays: &[&str]) -> Vec<String> {
    let all = display_units();
    let units = names.iter().filter(|n| !UNITS.iter().any(|(u, _)| u == *n));
    let shown = displays
        .iter()
        .filter(|d| !all.iter().any(|(x, _, _)| x == *d));
    units.chain(shown).map(|s| s.to_string()).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn picks_in_the_given_order_with_the_chosen_display_units() {
        let u = pick(&["rad/s", "1", "m/s"], &["rpm", "km/h"]);
        let names: Vec<&str> = u.iter().map(|u| u.name.as_str()).collect();
        assert_eq!(names, ["rad/s", "1", "m/s"]);
        assert_eq!(
            u[0].display_units,
            vec![("rpm".to_string(), 60.0 / (2.0 * PI))]
        );
        assert!(u[1].display_units.is_empty());
        assert_eq!(u[2].display_units, vec![("km/h".to_string(), 3.6)]);
        assert_eq!((u[0].s, u[0].rad), (-1, 1));
        // deg/s is not offered unless named.
        assert!(pick(&["rad/s"], &[])[0].display_units.is_empty());
    }

    #[test]
    fn unknown_names_are_left_out_and_reported() {
        assert_eq!(pick(&["m", "furlong"], &["deg"]).len(), 1);
        assert_eq!(
            unknown(&["m", "furlong"], &["deg", "mph"]),
            ["furlong", "mph"]
        );
        assert!(unknown(&["m"], &["deg"]).is_empty());
    }

    #[test]
    fn names_are_unique() {
        let mut n: Vec<&str> = UNITS.iter().map(|u| u.0).collect();
        n.sort_unstable();
        n.dedup();
        assert_eq!(n.len(), UNITS.len());
    }
}
