//! `Vehicle` and `Manoeuvre`: validated descriptions, loaded from a file or
//! TOML text, changed by dotted key through the same loader as a file.

use std::path::PathBuf;
use std::sync::Arc;

use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};

use compare::overrides::{self, OverrideError};

use crate::InputError;
use crate::convert;

/// The name of TOML text that came from no file, in error messages.
pub const NO_FILE: &str = "<string>";

/// An error of the workbench as an `InputError` with its message.
pub fn input_error(e: impl std::fmt::Display) -> PyErr {
    InputError::new_err(e.to_string())
}

/// The value at dotted `key` of `table`, if every part exists.
fn lookup<'t>(table: &'t toml::Table, key: &str) -> Option<&'t toml::Value> {
    let mut parts = key.split('.');
    let mut here = table.get(parts.next()?)?;
    for p in parts {
        here = here.as_table()?.get(p)?;
    }
    Some(here)
}

/// `key` of a description as a Python value; `KeyError` when absent.
fn get_key<T: serde::Serialize>(py: Python<'_>, value: &T, key: &str) -> PyResult<Py<PyAny>> {
    let table = toml::Table::try_from(value).map_err(input_error)?;
    let v = lookup(&table, key)
        .ok_or_else(|| pyo3::exceptions::PyKeyError::new_err(key.to_string()))?;
    convert::to_py(py, v)
}

fn override_error(e: OverrideError) -> PyErr {
    input_error(e)
}

/// A motorcycle: geometry, masses, inertias, wheels, drivetrain, steering
/// damper, aerodynamics and tires, validated as the workbench validates a
/// vehicle file (SI units, radians; the field names of
/// `fixtures/vehicles/paper_awd.toml`). Immutable: `replace` returns a new one.
#[pyclass(module = "awd._awd", frozen, eq)]
#[derive(Clone, PartialEq)]
pub struct Vehicle {
    /// The description (shared by the copies handed to runs).
    pub inner: Arc<vehicle::Vehicle>,
    /// The file it came from (or `<string>`), named in error messages.
    pub origin: PathBuf,
}

#[pymethods]
impl Vehicle {
    /// Read and validate a vehicle file (TOML). Raises `InputError` with
    /// the workbench's message (file, line, field, rule) on a bad file.
    #[staticmethod]
    fn load(path: PathBuf) -> PyResult<Self> {
        let inner = vehicle::Vehicle::from_file(&path).map_err(input_error)?;
        Ok(Self {
            inner: Arc::new(inner),
            origin: path,
        })
    }

    /// Parse and validate vehicle TOML text; `name` stands for the file in
    /// error messages.
    #[staticmethod]
    #[pyo3(signature = (text, name = NO_FILE))]
    fn from_toml(text: &str, name: &str) -> PyResult<Self> {
        let origin = PathBuf::from(name);
        let inner = vehicle::Vehicle::from_toml_str(text, &origin).map_err(input_error)?;
        Ok(Self {
            inner: Arc::new(inner),
            origin,
        })
    }

    /// A copy with the dotted keys of `changes` set, e.g.
    /// `{"geometry.trail": 0.1, "drive.front_split": 0.3}`, validated as a
    /// file with those values would be (same messages; an unknown key is
    /// an unknown field). Raises `InputError`.
    fn replace(&self, changes: &Bound<'_, PyDict>) -> PyResult<Self> {
        let c = convert::changes(changes)?;
        let inner =
            overrides::vehicle_with(&self.inner, &self.origin, &c).map_err(override_error)?;
        Ok(Self {
            inner: Arc::new(inner),
            origin: self.origin.clone(),
        })
    }

    /// The description as TOML text; `Vehicle.from_toml(v.to_toml()) == v`.
    fn to_toml(&self) -> PyResult<String> {
        overrides::vehicle_toml(&self.inner).map_err(override_error)
    }

    /// The value at a dotted key (`"geometry.trail"`), as a Python value;
    /// a table comes back as a dict. Raises `KeyError` when absent.
    fn get(&self, py: Python<'_>, key: &str) -> PyResult<Py<PyAny>> {
        get_key(py, self.inner.as_ref(), key)
    }

    fn __getitem__(&self, py: Python<'_>, key: &str) -> PyResult<Py<PyAny>> {
        self.get(py, key)
    }

    /// The machine's name.
    #[getter]
    fn name(&self) -> String {
        self.inner.name.clone()
    }

    /// The file it was read from (`<string>` for text).
    #[getter]
    fn origin(&self) -> String {
        self.origin.display().to_string()
    }

    /// Total mass Mr + Mf [kg].
    #[getter]
    fn total_mass(&self) -> f64 {
        self.inner.total_mass()
    }

    fn __repr__(&self) -> String {
        format!("Vehicle({:?}, origin={:?})", self.inner.name, self.origin())
    }

    /// Pickled as its TOML text (for Dask and multiprocessing).
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let py = slf.py();
        let me = slf.get();
        let ctor = py.get_type::<Self>().getattr("from_toml")?;
        let args = PyTuple::new(py, [me.to_toml()?, me.origin()])?;
        Ok((ctor, args))
    }
}

/// A manoeuvre: timing, initial condition, open-loop inputs and rider
/// loops (the format of `fixtures/manoeuvres/*.toml`), validated as a file.
/// A split sweep file (`[sweep]`) is not a manoeuvre: make the split a
/// parameter of `awd.sweep` instead. Immutable: `replace` returns a new one.
#[pyclass(module = "awd._awd", frozen, eq)]
#[derive(Clone, PartialEq)]
pub struct Manoeuvre {
    /// The description.
    pub inner: Arc<compare::Manoeuvre>,
    /// The file it came from (or `<string>`); a road file is relative to it.
    pub origin: PathBuf,
}

#[pymethods]
impl Manoeuvre {
    /// Read and validate a manoeuvre file (TOML). Raises `InputError`.
    #[staticmethod]
    fn load(path: PathBuf) -> PyResult<Self> {
        let inner = compare::Manoeuvre::from_file(&path).map_err(input_error)?;
        Ok(Self {
            inner: Arc::new(inner),
            origin: path,
        })
    }

    /// Parse and validate manoeuvre TOML text; `name` stands for the file
    /// in error messages (and a road file is found relative to it).
    #[staticmethod]
    #[pyo3(signature = (text, name = NO_FILE))]
    fn from_toml(text: &str, name: &str) -> PyResult<Self> {
        let origin = PathBuf::from(name);
        let inner = compare::Manoeuvre::from_toml_str(text, &origin).map_err(input_error)?;
        Ok(Self {
            inner: Arc::new(inner),
            origin,
        })
    }

    /// A copy with the dotted keys of `changes` set, e.g.
    /// `{"initial.speed_mps": 12.0, "duration_s": 5.0}`, validated as a
    /// file would be. Raises `InputError`.
    fn replace(&self, changes: &Bound<'_, PyDict>) -> PyResult<Self> {
        let c = convert::changes(changes)?;
        let inner =
            overrides::manoeuvre_with(&self.inner, &self.origin, &c).map_err(override_error)?;
        Ok(Self {
            inner: Arc::new(inner),
            origin: self.origin.clone(),
        })
    }

    /// The description as TOML text.
    fn to_toml(&self) -> PyResult<String> {
        overrides::manoeuvre_toml(&self.inner).map_err(override_error)
    }

    /// The value at a dotted key, as a Python value. Raises `KeyError`.
    fn get(&self, py: Python<'_>, key: &str) -> PyResult<Py<PyAny>> {
        get_key(py, self.inner.as_ref(), key)
    }

    fn __getitem__(&self, py: Python<'_>, key: &str) -> PyResult<Py<PyAny>> {
        self.get(py, key)
    }

    /// The manoeuvre's name.
    #[getter]
    fn name(&self) -> String {
        self.inner.name.clone()
    }

    /// Length of the run [s].
    #[getter]
    fn duration_s(&self) -> f64 {
        self.inner.duration_s
    }

    /// The file it was read from (`<string>` for text).
    #[getter]
    fn origin(&self) -> String {
        self.origin.display().to_string()
    }

    fn __repr__(&self) -> String {
        format!(
            "Manoeuvre({:?}, duration_s={}, origin={:?})",
            self.inner.name,
            self.inner.duration_s,
            self.origin()
        )
    }

    /// Pickled as its TOML text.
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let py = slf.py();
        let me = slf.get();
        let ctor = py.get_type::<Self>().getattr("from_toml")?;
        let args = PyTuple::new(py, [me.to_toml()?, me.origin()])?;
        Ok((ctor, args))
    }
}
