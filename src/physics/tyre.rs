//! Tyre longitudinal friction (Ting & Lin 2004 mu-slip curve) and slip.

/// Friction coefficient at slip `lambda`: 2 mu_o lambda_o lambda / (lambda_o^2 + lambda^2).
/// Odd in lambda, so a wheel spinning faster than the ground (traction slip,
/// lambda < 0) pushes the car forward, and the force reverses with the
/// sliding direction.
pub fn mu(lambda: f64, mu_o: f64, lambda_o: f64) -> f64 {
    2.0 * mu_o * lambda_o * lambda / (lambda_o * lambda_o + lambda * lambda)
}

/// Longitudinal slip of a wheel whose hub moves at `v` (forward positive) and
/// spins at `omega` (positive rolling forward).
///
/// Braking slip (v - omega rw) / v as in the paper when |v| >= |omega rw|;
/// the denominator max(|v|, |omega rw|, v_eps) keeps it bounded (|lambda| <= 2)
/// when the car stops or reverses and when the wheel spins faster than the
/// ground, and it is C1 across lambda = 0.
pub fn slip(v: f64, omega: f64, rw: f64, v_eps: f64) -> f64 {
    let vw = omega * rw;
    (v - vw) / v.abs().max(vw.abs()).max(v_eps)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn peak_at_lambda_o() {
        let (m, l) = (1.0, 0.22);
        assert!((mu(l, m, l) - m).abs() < 1e-15);
        for x in [0.05, 0.1, 0.2, 0.25, 0.5, 1.0] {
            assert!(mu(x, m, l) <= m + 1e-15);
            assert!((mu(-x, m, l) + mu(x, m, l)).abs() < 1e-15);
        }
        // locked wheel
        assert!((mu(1.0, 1.0, 0.22) - 0.44 / 1.0484).abs() < 1e-12);
    }

    #[test]
    fn slip_guards() {
        assert_eq!(slip(20.0, 20.0 / 0.3, 0.3, 0.1), 0.0);
        assert!((slip(20.0, 0.0, 0.3, 0.1) - 1.0).abs() < 1e-15);
        // stopped car, spinning wheel: bounded traction slip
        assert!((slip(0.0, 10.0, 0.3, 0.1) + 1.0).abs() < 1e-15);
        // both at rest: no NaN
        assert_eq!(slip(0.0, 0.0, 0.3, 0.1), 0.0);
        // reversing car, locked wheel: slip negative, force reverses
        assert!((slip(-2.0, 0.0, 0.3, 0.1) + 1.0).abs() < 1e-15);
    }
}
