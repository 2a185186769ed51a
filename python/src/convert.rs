//! Python values to TOML values and back, for dotted-key changes
//! (`Vehicle.replace`) and reads (`Vehicle.get`).

use pyo3::IntoPyObjectExt as _;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};

use crate::InputError;

/// A Python value as a TOML value: bool, int, float (numpy scalars
/// included), str, list/tuple, dict.
pub fn to_toml(key: &str, v: &Bound<'_, PyAny>) -> PyResult<toml::Value> {
    if v.is_instance_of::<PyBool>() {
        return Ok(toml::Value::Boolean(v.extract()?));
    }
    if v.is_instance_of::<PyInt>() {
        return Ok(toml::Value::Integer(v.extract()?));
    }
    if v.is_instance_of::<PyFloat>() {
        return Ok(toml::Value::Float(v.extract()?));
    }
    if let Ok(s) = v.cast::<PyString>() {
        return Ok(toml::Value::String(s.extract()?));
    }
    if let Ok(d) = v.cast::<PyDict>() {
        let mut t = toml::Table::new();
        for (k, x) in d.iter() {
            let k: String = k.extract()?;
            let value = to_toml(&format!("{key}.{k}"), &x)?;
            t.insert(k, value);
        }
        return Ok(toml::Value::Table(t));
    }
    if v.is_instance_of::<PyList>() || v.is_instance_of::<PyTuple>() {
        let items: Vec<Bound<'_, PyAny>> = v.extract()?;
        return items
            .iter()
            .map(|x| to_toml(key, x))
            .collect::<PyResult<Vec<_>>>()
            .map(toml::Value::Array);
    }
    // numpy scalars and other numbers: an index (integer) first, then a float.
    if v.hasattr("__index__")? {
        return Ok(toml::Value::Integer(v.extract()?));
    }
    if let Ok(x) = v.extract::<f64>() {
        return Ok(toml::Value::Float(x));
    }
    if let Ok(items) = v.call_method0("tolist") {
        return to_toml(key, &items);
    }
    Err(InputError::new_err(format!(
        "key `{key}`: a value of type {} has no TOML form (use a number, str, bool, list or dict)",
        v.get_type().name()?
    )))
}

/// A TOML value as a Python value.
pub fn to_py(py: Python<'_>, v: &toml::Value) -> PyResult<Py<PyAny>> {
    match v {
        toml::Value::Boolean(b) => b.into_py_any(py),
        toml::Value::Integer(i) => i.into_py_any(py),
        toml::Value::Float(x) => x.into_py_any(py),
        toml::Value::String(s) => s.into_py_any(py),
        toml::Value::Datetime(d) => d.to_string().into_py_any(py),
        toml::Value::Array(a) => {
            let items = a
                .iter()
                .map(|x| to_py(py, x))
                .collect::<PyResult<Vec<_>>>()?;
            items.into_py_any(py)
        }
        toml::Value::Table(t) => {
            let d = PyDict::new(py);
            for (k, x) in t {
                d.set_item(k, to_py(py, x)?)?;
            }
            d.into_py_any(py)
        }
    }
}

/// The changes of a `replace` call: (dotted key, TOML value) in the dict's order.
pub fn changes(d: &Bound<'_, PyDict>) -> PyResult<Vec<(String, toml::Value)>> {
    d.iter()
        .map(|(k, v)| {
            let k: String = k
                .extract()
                .map_err(|_| InputError::new_err("replace: every key must be a str"))?;
            let value = to_toml(&k, &v)?;
            Ok((k, value))
        })
        .collect()
}
