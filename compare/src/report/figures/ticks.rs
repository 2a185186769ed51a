//! Tick labels: short, with as many decimals as the axis span needs,
//! scientific for very small or very large spans.

/// Tick values smaller than this fraction of the axis span print as 0
/// (round-off of the tick steps) [-].
const TICK_ZERO_REL: f64 = 1.0e-9;
/// Axis spans below 10^this use scientific tick labels [-].
const TICK_MIN_MAG: i32 = -3;
/// Axis spans from 10^this use scientific tick labels [-].
const TICK_MAX_MAG: i32 = 6;
/// Significant digits of tick labels [-].
const TICK_DIGITS: usize = 4;

/// `text` without trailing zeros after a decimal point (and without the point).
fn trim_zeros(text: &str) -> String {
    if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        text.to_string()
    }
}

/// A tick label for value `v` on an axis spanning `span`: plain with as
/// many decimals as the span needs ([`TICK_DIGITS`] significant digits of
/// the span), scientific for very small or very large spans, `0` for
/// round-off next to zero.
pub(crate) fn tick(v: f64, span: f64) -> String {
    let span = span.abs();
    if !v.is_finite() || v.abs() <= TICK_ZERO_REL * span {
        return "0".to_string();
    }
    let mag = if span > 0.0 {
        span.log10().floor() as i32
    } else {
        v.abs().log10().floor() as i32
    };
    if !(TICK_MIN_MAG..TICK_MAX_MAG).contains(&mag) {
        let s = format!("{v:.2e}");
        return match s.split_once('e') {
            Some((m, e)) => format!("{}e{e}", trim_zeros(m)),
            None => s,
        };
    }
    let decimals = usize::try_from((TICK_DIGITS as i32 - 2 - mag).max(0)).unwrap_or(0);
    let s = trim_zeros(&format!("{v:.decimals$}"));
    if s == "-0" { "0".to_string() } else { s }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_are_short() {
        assert_eq!(tick(0.0, 30.0), "0");
        assert_eq!(tick(1.5, 30.0), "1.5");
        assert_eq!(tick(5.0, 30.0), "5");
        assert_eq!(tick(1430.0, 100.0), "1430");
        assert_eq!(tick(0.075, 0.1), "0.075");
        assert_eq!(tick(-2.22e-16, 1.2), "0");
        assert_eq!(tick(2.0e-12, 4.0e-12), "2e-12");
        assert_eq!(tick(-1.5e-12, 4.0e-12), "-1.5e-12");
        assert_eq!(tick(2.5e6, 1.0e7), "2.5e6");
    }
}
