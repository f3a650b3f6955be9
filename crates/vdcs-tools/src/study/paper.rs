//! The paper's published numbers (Elkady & Elmarakbi 2012, Tables 2 and 3,
//! copied from docs/paper-checks.md section 1) and the metrics they are
//! given for. Kept apart from the checks and the report so that both read
//! the same figures without importing each other.

use super::cases::Case;

/// The impact speeds of the paper's tables [km/h].
pub const TABLE2_SPEEDS: [f64; 5] = [25.0, 40.0, 55.0, 70.0, 85.0];

/// A column of study.csv after the scenario, case and speed; the order is
/// the order of `Row::values`, fixed by `table::STUDY_COLUMNS`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Metric {
    Crush,
    Deceleration,
    Pitch,
    PitchAcc,
    Yaw,
    YawRate,
    YawAcc,
}

impl Metric {
    /// Every metric in `Row::values` order.
    pub const ALL: [Metric; 7] = [
        Metric::Crush,
        Metric::Deceleration,
        Metric::Pitch,
        Metric::PitchAcc,
        Metric::Yaw,
        Metric::YawRate,
        Metric::YawAcc,
    ];

    /// Position in `Row::values` (and, after three, in study.csv).
    pub fn index(self) -> usize {
        self as usize
    }

    /// The title with its unit, as the full-frontal tables print it.
    pub fn title(self) -> &'static str {
        match self {
            Metric::Crush => "max deformation (m)",
            Metric::Deceleration => "max deceleration (g)",
            Metric::Pitch => "max pitch (deg)",
            Metric::PitchAcc => "max pitch acceleration (deg/s^2)",
            Metric::Yaw => "max yaw (deg)",
            Metric::YawRate => "max yaw rate (deg/s)",
            Metric::YawAcc => "max yaw acceleration (deg/s^2)",
        }
    }

    /// The title in the offset table: there the crush is the impacted
    /// side's, not the larger of the two.
    pub fn offset_title(self) -> &'static str {
        match self {
            Metric::Crush => "max deformation, impacted side (m)",
            m => m.title(),
        }
    }
}

/// (metric, rows per case in `Case::ALL` order, one value per
/// `TABLE2_SPEEDS`) -- the paper's Table 2, full frontal impact, copied
/// from the spec, section 8.
pub const TABLE2: [(Metric, [[f64; 5]; 4]); 4] = [
    (
        Metric::Crush,
        [
            [0.2422, 0.4388, 0.6309, 0.8491, 1.0895],
            [0.2306, 0.4258, 0.6187, 0.8397, 1.0798],
            [0.2309, 0.4248, 0.6181, 0.8381, 1.0798],
            [0.2309, 0.4247, 0.6177, 0.8368, 1.0777],
        ],
    ),
    (
        Metric::Deceleration,
        [
            [16.5988, 25.5868, 31.8283, 36.0064, 39.7748],
            [17.2676, 25.4312, 31.5362, 35.7414, 39.6217],
            [17.3548, 25.8653, 31.5831, 35.8, 39.6868],
            [17.3548, 25.9496, 31.6441, 35.8297, 39.7053],
        ],
    ),
    (
        Metric::Pitch,
        [
            [3.562, 6.5493, 9.6528, 12.8438, 16.3658],
            [5.7222, 10.2092, 15.426, 20.5462, 26.2699],
            [2.7121, 5.2219, 7.6425, 10.0766, 12.904],
            [1.0553, 2.147, 2.9148, 3.2913, 3.5714],
        ],
    ),
    (
        Metric::PitchAcc,
        [
            [842.193, 1645.342, 1907.999, 2166.181, 2505.821],
            [1127.298, 2026.855, 2376.793, 3275.938, 3950.203],
            [851.602, 1439.692, 1599.415, 1755.704, 2111.722],
            [417.494, 940.9045, 992.9309, 1002.639, 1009.241],
        ],
    ),
];

/// (metric, the paper's free-rolling row per `TABLE2_SPEEDS`) -- the
/// paper's Table 3, offset impact, left side hit, the crush being the
/// impacted side's; copied from the spec, section 10. The controlled rows
/// are deliberately not given (they test how plant and controllers
/// generalize), and the paper gives no yaw rate.
pub const TABLE3_FREE_ROLLING: [(Metric, [f64; 5]); 6] = [
    (Metric::Crush, [0.2920, 0.5264, 0.7780, 1.0588, 1.3846]),
    (
        Metric::Deceleration,
        [14.0494, 20.8693, 24.0283, 25.9726, 26.8992],
    ),
    (Metric::Pitch, [3.4484, 6.3885, 8.9448, 12.2006, 15.7990]),
    (
        Metric::PitchAcc,
        [639.98, 1156.75, 1293.90, 1412.79, 1403.89],
    ),
    (Metric::Yaw, [2.5547, 16.2817, 46.2297, 106.3904, 258.4531]),
    (Metric::YawAcc, [320.77, 949.03, 1590.85, 2514.02, 3909.89]),
];

/// The paper's Table 2 value of `metric` for `case` at `TABLE2_SPEEDS[speed]`;
/// `None` for a metric Table 2 does not give (the yaw ones).
pub fn table2(metric: Metric, case: Case, speed: usize) -> Option<f64> {
    let ci = Case::ALL.iter().position(|&c| c == case)?;
    TABLE2
        .iter()
        .find(|(m, _)| *m == metric)
        .map(|(_, rows)| rows[ci][speed])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::study::table::STUDY_COLUMNS;

    #[test]
    fn metric_indices_follow_the_study_columns() {
        let columns = [
            "max_deformation_m",
            "max_deceleration_g",
            "max_pitch_deg",
            "max_pitch_acc_deg_s2",
            "max_yaw_deg",
            "max_yaw_rate_deg_s",
            "max_yaw_acc_deg_s2",
        ];
        for (k, m) in Metric::ALL.into_iter().enumerate() {
            assert_eq!(m.index(), k);
            assert_eq!(STUDY_COLUMNS[3 + m.index()], columns[k], "{m:?}");
        }
    }

    #[test]
    fn table2_cells_by_metric_and_case() {
        assert_eq!(table2(Metric::Pitch, Case::UnderPitch, 3), Some(3.2913));
        assert_eq!(table2(Metric::Crush, Case::FreeRolling, 0), Some(0.2422));
        assert_eq!(table2(Metric::Yaw, Case::Abs, 0), None);
    }

    #[test]
    fn only_the_offset_crush_title_differs() {
        for m in Metric::ALL {
            assert_eq!(m.offset_title() == m.title(), m != Metric::Crush, "{m:?}");
        }
    }
}
