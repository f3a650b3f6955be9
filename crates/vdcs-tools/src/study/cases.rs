//! The scenarios and VDCS cases of the study and what each needs.

use super::error::UnknownName;
use super::signals;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Scenario {
    Full,
    Offset,
}

impl Scenario {
    pub const ALL: [Scenario; 2] = [Scenario::Full, Scenario::Offset];

    pub fn name(self) -> &'static str {
        match self {
            Scenario::Full => "full",
            Scenario::Offset => "offset",
        }
    }

    /// Value of the plant's `scenario` parameter.
    pub fn plant_code(self) -> i32 {
        match self {
            Scenario::Full => 0,
            Scenario::Offset => 1,
        }
    }

    pub fn parse(s: &str) -> Result<Scenario, UnknownName> {
        Scenario::ALL
            .into_iter()
            .find(|c| c.name() == s)
            .ok_or_else(|| UnknownName::Scenario(s.to_string()))
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Case {
    FreeRolling,
    Abs,
    AntiPitch,
    UnderPitch,
}

impl Case {
    pub const ALL: [Case; 4] = [
        Case::FreeRolling,
        Case::Abs,
        Case::AntiPitch,
        Case::UnderPitch,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Case::FreeRolling => "free_rolling",
            Case::Abs => "abs",
            Case::AntiPitch => "anti_pitch",
            Case::UnderPitch => "under_pitch",
        }
    }

    /// Legend label, as the paper names the cases.
    pub fn label(self) -> &'static str {
        match self {
            Case::FreeRolling => "free rolling",
            Case::Abs => "ABS",
            Case::AntiPitch => "ABS + anti-pitch",
            Case::UnderPitch => "ABS + under-pitch",
        }
    }

    pub fn parse(s: &str) -> Result<Case, UnknownName> {
        Case::ALL
            .into_iter()
            .find(|c| c.name() == s)
            .ok_or_else(|| UnknownName::Case(s.to_string()))
    }

    /// Both active-suspension cases run together with the ABS.
    pub fn uses_abs(self) -> bool {
        self != Case::FreeRolling
    }

    /// The ActiveSuspension `mode` of the case, if it has active suspension.
    pub fn suspension_mode(self) -> Option<i32> {
        match self {
            Case::AntiPitch => Some(signals::AS_MODE_ANTI_PITCH),
            Case::UnderPitch => Some(signals::AS_MODE_UNDER_PITCH),
            _ => None,
        }
    }
}

/// Which controllers ran: ours, or a user's FMU in place of our ABS or
/// active suspension. Tables label each case by the controller that ran it
/// and show the paper's values for a user's controller as a reference only
/// (the paper's tolerances are for the paper's ABS, not for someone
/// else's controller).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Who {
    /// The model name of a user's FMU in place of our ABS.
    pub abs: Option<String>,
    /// The model name of a user's FMU in place of our active suspension.
    pub suspension: Option<String>,
    /// Whether our FMUs ran through FMI 3.0 (`study --fmi 3`).
    pub fmi3: bool,
}

impl Who {
    /// Our own three FMUs.
    pub fn ours() -> Who {
        Who::default()
    }

    /// The master's name in the reports: "FMI 2.0 master" or "FMI 3.0
    /// master", the version our FMUs ran through.
    pub fn master(&self) -> &'static str {
        if self.fmi3 {
            "FMI 3.0 master"
        } else {
            "FMI 2.0 master"
        }
    }

    /// The case's label: the paper's name with our controllers, the user
    /// controller's name where it ran ("SlipBrake + anti-pitch").
    pub fn label(&self, case: Case) -> String {
        let brake = self.abs.as_deref().unwrap_or("ABS");
        let susp = |mode: &str| match &self.suspension {
            Some(name) => format!("{name} ({mode} mode)"),
            None => mode.to_string(),
        };
        match case {
            Case::FreeRolling => case.label().to_string(),
            Case::Abs => brake.to_string(),
            Case::AntiPitch => format!("{brake} + {}", susp("anti-pitch")),
            Case::UnderPitch => format!("{brake} + {}", susp("under-pitch")),
        }
    }

    /// Whether a user's controller ran in this case.
    pub fn is_users(&self, case: Case) -> bool {
        (self.abs.is_some() && case.uses_abs())
            || (self.suspension.is_some() && case.suspension_mode().is_some())
    }

    /// The user's controllers as a phrase ("SlipBrake in place of the ABS"),
    /// None for ours.
    pub fn users(&self) -> Option<String> {
        let mut v = Vec::new();
        if let Some(a) = &self.abs {
            v.push(format!("{a} in place of the ABS"));
        }
        if let Some(s) = &self.suspension {
            v.push(format!("{s} in place of the active suspension"));
        }
        (!v.is_empty()).then(|| v.join(", "))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_cases_need_the_right_controllers() {
        for c in Case::ALL {
            assert_eq!(Case::parse(c.name()).unwrap(), c);
        }
        for s in Scenario::ALL {
            assert_eq!(Scenario::parse(s.name()).unwrap(), s);
        }
        assert_eq!(Case::parse("ABS"), Err(UnknownName::Case("ABS".into())));
        assert_eq!(
            Scenario::parse("side").unwrap_err().to_string(),
            "unknown scenario \"side\" (full, offset)"
        );
        assert!(!Case::FreeRolling.uses_abs() && Case::FreeRolling.suspension_mode().is_none());
        assert!(Case::Abs.uses_abs() && Case::Abs.suspension_mode().is_none());
        assert_eq!(Case::AntiPitch.suspension_mode(), Some(1));
        assert_eq!(Case::UnderPitch.suspension_mode(), Some(2));
        assert!(Case::UnderPitch.uses_abs());
    }

    #[test]
    fn cases_are_labelled_by_the_controller_that_ran() {
        let ours = Who::ours();
        assert_eq!(ours.label(Case::UnderPitch), "ABS + under-pitch");
        assert!(!Case::ALL.iter().any(|&c| ours.is_users(c)));
        let brake = Who {
            abs: Some("SlipBrake".into()),
            suspension: None,
            fmi3: false,
        };
        assert_eq!(brake.label(Case::Abs), "SlipBrake");
        assert_eq!(brake.label(Case::AntiPitch), "SlipBrake + anti-pitch");
        assert_eq!(brake.label(Case::FreeRolling), "free rolling");
        assert!(brake.is_users(Case::UnderPitch) && !brake.is_users(Case::FreeRolling));
        let susp = Who {
            abs: None,
            suspension: Some("MySusp".into()),
            fmi3: false,
        };
        assert_eq!(
            susp.label(Case::UnderPitch),
            "ABS + MySusp (under-pitch mode)"
        );
        assert!(!susp.is_users(Case::Abs) && susp.is_users(Case::AntiPitch));
    }
}
