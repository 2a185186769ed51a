//! A run's time series as named columns, built from the signal tables:
//! `t_s`, the observation's signals with the input torques, the balances
//! when asked, then the plant's own signals. `timeseries.csv` is these
//! columns, and Python's columns are these columns, not the CSV read back.

use std::fmt::Write as _;

use crate::signals::{self, INPUT_SIGNALS, SIGNALS, Signal, SignalInfo, s};
use symbolic::balance::Balance;

use crate::run::Sample;

/// The time column, first.
pub const TIME: SignalInfo = SignalInfo {
    name: "t_s",
    unit: "s",
    description: "time of the control tick",
};

/// Balance columns, after the observation's when balances are given
/// (eqs. 29–31).
pub const BALANCE_SIGNALS: [Signal<Balance>; 3] = [
    s(
        "balance_force_n",
        "N",
        "force balance residual |ΔF| (eq. 29)",
        |b| b.force_n,
    ),
    s(
        "balance_moment_nm",
        "N m",
        "moment balance residual |ΔM| about A (eq. 30)",
        |b| b.moment_nm,
    ),
    s(
        "balance_power_w",
        "W",
        "power balance residual ΔP (eq. 31)",
        |b| b.power_w,
    ),
];

/// One column: what it is and one cell per sample (`None`: empty).
#[derive(Debug, Clone, PartialEq)]
pub struct Column {
    /// Name, unit and meaning.
    pub info: SignalInfo,
    /// One cell per sample, in time order (`None`: no value).
    pub cells: Vec<Option<f64>>,
}

/// The columns' infos in order, without values: `t_s`, the observation's
/// signals with the input torques after the first [`signals::HEAD_LEN`],
/// the balances when `with_balances`, then `extra`.
pub fn header(with_balances: bool, extra: &[SignalInfo]) -> Vec<SignalInfo> {
    let (head, tail) = SIGNALS.split_at(signals::HEAD_LEN);
    let mut h = vec![TIME];
    h.extend(head.iter().map(Signal::info));
    h.extend(INPUT_SIGNALS.iter().map(Signal::info));
    h.extend(tail.iter().map(Signal::info));
    if with_balances {
        h.extend(BALANCE_SIGNALS.iter().map(Signal::info));
    }
    h.extend_from_slice(extra);
    h
}

/// The time series of `samples` as [`header`]'s columns. With `balances`
/// (one per sample) the balance columns are there, a `None` balance an empty
/// cell; `extras` holds one row of `extra`'s values per sample (a missing
/// row or value is an empty cell).
pub fn columns(
    samples: &[Sample],
    balances: Option<&[Option<Balance>]>,
    extra: &[SignalInfo],
    extras: &[Vec<f64>],
) -> Vec<Column> {
    let (head, tail) = SIGNALS.split_at(signals::HEAD_LEN);
    let mut cols = Vec::new();
    let mut push = |info: SignalInfo, cell: &dyn Fn(usize, &Sample) -> Option<f64>| {
        cols.push(Column {
            info,
            cells: samples
                .iter()
                .enumerate()
                .map(|(i, x)| cell(i, x))
                .collect(),
        });
    };
    push(TIME, &|_, x| Some(x.t_s));
    for sig in head {
        push(sig.info(), &|_, x| Some((sig.get)(&x.observation)));
    }
    for sig in &INPUT_SIGNALS {
        push(sig.info(), &|_, x| Some((sig.get)(&x.inputs)));
    }
    for sig in tail {
        push(sig.info(), &|_, x| Some((sig.get)(&x.observation)));
    }
    if let Some(b) = balances {
        for sig in &BALANCE_SIGNALS {
            push(sig.info(), &|i, _| {
                b.get(i).copied().flatten().map(|b| (sig.get)(&b))
            });
        }
    }
    for (k, info) in extra.iter().enumerate() {
        push(*info, &|i, _| extras.get(i).and_then(|r| r.get(k)).copied());
    }
    cols
}

/// `columns` as CSV text: a header row of names, then one row per sample,
/// numbers in shortest round-trip form (`1e-7`, `15.0`, `NaN`), an empty
/// cell for `None`.
pub fn csv(columns: &[Column]) -> String {
    let rows = columns.first().map_or(0, |c| c.cells.len());
    let names: Vec<&str> = columns.iter().map(|c| c.info.name).collect();
    let mut out = names.join(",");
    out.push('\n');
    for i in 0..rows {
        for (k, c) in columns.iter().enumerate() {
            if k > 0 {
                out.push(',');
            }
            if let Some(x) = c.cells.get(i).copied().flatten() {
                // Writing to a String cannot fail.
                let _ = write!(out, "{x:?}");
            }
        }
        out.push('\n');
    }
    out
}
