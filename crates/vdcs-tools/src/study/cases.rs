//! The scenarios and VDCS cases of the study and what each needs.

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

    pub fn parse(s: &str) -> Result<Scenario, String> {
        Scenario::ALL
            .into_iter()
            .find(|c| c.name() == s)
            .ok_or_else(|| format!("unknown scenario {s:?} (full, offset)"))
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

    pub fn parse(s: &str) -> Result<Case, String> {
        Case::ALL
            .into_iter()
            .find(|c| c.name() == s)
            .ok_or_else(|| {
                format!("unknown case {s:?} (free_rolling, abs, anti_pitch, under_pitch)")
            })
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
        assert!(Case::parse("ABS").is_err());
        assert!(!Case::FreeRolling.uses_abs() && Case::FreeRolling.suspension_mode().is_none());
        assert!(Case::Abs.uses_abs() && Case::Abs.suspension_mode().is_none());
        assert_eq!(Case::AntiPitch.suspension_mode(), Some(1));
        assert_eq!(Case::UnderPitch.suspension_mode(), Some(2));
        assert!(Case::UnderPitch.uses_abs());
    }
}
