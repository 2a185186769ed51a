//! What the runs mean: model-against-model errors, per-run metrics, the
//! steady-turn verification, the model family's steady turn and modes, the
//! AWD metrics, the slip regime's metrics, the root loci and the modal report.
//! May use `scenario`, `observation`, `plant`, `run`, `parallel`, `text_table`; never `suite` or `report`.

pub mod awd;
pub mod closed_loop;
pub mod comparison;
pub mod family_modes;
pub mod metrics;
pub mod modal_report;
pub mod multibody_locus;
pub mod roll_sweep;
pub mod root_locus;
pub mod slip_comparison;
pub mod slip_metrics;
pub mod steady_family;
pub mod steady_turn;
pub mod sweep_diagnosis;
pub mod trim_report;
