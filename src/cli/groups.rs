//! `--group-by FIELD`: the input's points split by the value of one attribute (a GeoJSON
//! property, a CSV column, a .dbf field, a LAS point's `classification` or
//! `point_source_id`), so that a method runs once per group.
//!
//! Groups are ordered by key: `null` (points whose record has no value) first, then
//! booleans, numbers (numerically), strings (by their bytes), and any other JSON value by
//! its text. Every point is in exactly one group.

use super::error::CliError;
use outliner::io::attributes::{Attributes, Field};
use outliner::io::input::InputPoints;
use serde_json::{Map, Value};
use std::cmp::Ordering;
use std::collections::BTreeMap;

/// One group: its key and its points' positions in the input, increasing.
#[derive(Debug, Clone, PartialEq)]
pub struct Group {
    /// The field's value, as the input has it.
    pub key: Value,
    /// The positions of the group's points in the input.
    pub positions: Vec<usize>,
}

impl Group {
    /// The group as messages name it: `district=north`, `classification=6`.
    pub fn name(&self, field: &str) -> String {
        match &self.key {
            Value::String(text) => format!("{field}={text}"),
            other => format!("{field}={other}"),
        }
    }
}

/// A key in the order groups come in.
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord)]
enum Key {
    Null,
    Bool(bool),
    Number(Number),
    Text(String),
    Other(String),
}

/// A number key: integers exactly, other numbers by value (never an integral value, so
/// that 6 and 6.0 are one group; never NaN, which JSON has not).
#[derive(Debug, Clone, Copy, PartialEq)]
enum Number {
    Integer(i64),
    Float(f64),
}

impl Number {
    fn of(value: f64) -> Number {
        // i64's range is [-2^63, 2^63); integral doubles in it convert exactly.
        let range = -9.223_372_036_854_776e18..9.223_372_036_854_776e18;
        if value.fract() == 0.0 && range.contains(&value) {
            Number::Integer(value as i64)
        } else {
            Number::Float(value)
        }
    }

    fn approximate(self) -> f64 {
        match self {
            Number::Integer(i) => i as f64,
            Number::Float(x) => x,
        }
    }
}

impl Eq for Number {}

impl Ord for Number {
    fn cmp(&self, other: &Number) -> Ordering {
        match (self, other) {
            (Number::Integer(a), Number::Integer(b)) => a.cmp(b),
            _ => self.approximate().total_cmp(&other.approximate()),
        }
    }
}

impl PartialOrd for Number {
    fn partial_cmp(&self, other: &Number) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

fn key_of(value: &Value) -> Key {
    match value {
        Value::Null => Key::Null,
        Value::Bool(b) => Key::Bool(*b),
        Value::Number(n) => match n.as_i64() {
            Some(i) => Key::Number(Number::Integer(i)),
            None => n
                .as_f64()
                .map_or(Key::Other(n.to_string()), |x| Key::Number(Number::of(x))),
        },
        Value::String(s) => Key::Text(s.clone()),
        other => Key::Other(other.to_string()),
    }
}

/// Splits `read`'s points by the value of `field`, groups ordered by key. An input
/// without that field is an error naming the fields it has.
pub fn split(read: &InputPoints, field: &str, input: &str) -> Result<Vec<Group>, CliError> {
    let table = &read.attributes;
    let column = find_field(table, field, input)?;
    // One key per record, then the points of each record's group.
    let mut by_key: BTreeMap<Key, usize> = BTreeMap::new();
    let records = table.len_records();
    let keys: Vec<Key> = (0..records).map(|r| key_of(&column.value(r))).collect();
    for (record, key) in keys.iter().enumerate() {
        by_key.entry(key.clone()).or_insert(record);
    }
    let mut groups: Vec<Group> = by_key
        .values()
        .map(|&first| Group {
            key: column.value(first),
            positions: Vec::new(),
        })
        .collect();
    let rank: BTreeMap<&Key, usize> = by_key.keys().enumerate().map(|(k, key)| (key, k)).collect();
    let group_of_record: Vec<usize> = keys.iter().map(|key| rank[key]).collect();
    for point in 0..read.points.len() {
        let record = table.record(point);
        let group = group_of_record.get(record).copied().ok_or_else(|| {
            CliError::Usage(format!(
                "{input}: point {point} has no record in the attribute table (--group-by {field})"
            ))
        })?;
        groups[group].positions.push(point);
    }
    groups.retain(|g| !g.positions.is_empty());
    Ok(groups)
}

fn find_field<'a>(table: &'a Attributes, field: &str, input: &str) -> Result<&'a Field, CliError> {
    if let Some(column) = table.field(field) {
        return Ok(column);
    }
    if table.is_empty() {
        return Err(CliError::Usage(format!(
            "{input}: --group-by {field}: the input has no attributes to group by (they come \
             from GeoJSON properties, CSV columns, shapefile .dbf fields, FlatGeobuf properties \
             and LAS classification/point_source_id)"
        )));
    }
    let names: Vec<&str> = table.fields.iter().map(|f| f.name.as_str()).collect();
    Err(CliError::Usage(format!(
        "{input}: --group-by {field}: no such field (the input has {})",
        names.join(", ")
    )))
}

/// The properties of the one record all of `read`'s points belong to (one GeoJSON
/// feature, one shapefile shape), so that a result made from one input feature carries
/// them; `None` when the points come from several records or there are no attributes.
pub fn one_record_properties(read: &InputPoints) -> Option<Map<String, Value>> {
    let table = &read.attributes;
    if table.is_empty() || read.points.is_empty() {
        return None;
    }
    let first = table.record(0);
    if (1..read.points.len()).any(|p| table.record(p) != first) {
        return None;
    }
    Some(
        table
            .fields
            .iter()
            .map(|f| (f.name.clone(), f.value(first)))
            .collect(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use outliner::io::attributes::Values;
    use serde_json::json;

    fn points_with(values: Values, record_of: Option<Vec<u32>>, n: usize) -> InputPoints {
        let mut read = InputPoints::new(vec![[0.0, 0.0]; n]);
        read.attributes = Attributes {
            fields: vec![Field {
                name: "k".into(),
                values,
            }],
            record_of,
        };
        read
    }

    #[test]
    fn groups_come_by_key_and_hold_every_point() {
        let values = Values::Json(vec![
            json!("b"),
            json!(2),
            json!(null),
            json!("a"),
            json!(2.0),
            json!(10),
        ]);
        let read = points_with(values, None, 6);
        let groups = split(&read, "k", "in").unwrap();
        let keys: Vec<&Value> = groups.iter().map(|g| &g.key).collect();
        assert_eq!(
            keys,
            [
                &json!(null),
                &json!(2),
                &json!(10),
                &json!("a"),
                &json!("b")
            ]
        );
        assert_eq!(groups[1].positions, [1, 4]);
        let total: usize = groups.iter().map(|g| g.positions.len()).sum();
        assert_eq!(total, 6);
        assert_eq!(groups[1].name("k"), "k=2");
        assert_eq!(groups[4].name("k"), "k=b");
    }

    #[test]
    fn records_shared_by_points_group_together() {
        let values = Values::Text(vec!["x".into(), "y".into(), "x".into()]);
        let read = points_with(values, Some(vec![0, 0, 1, 2, 2]), 5);
        let groups = split(&read, "k", "in").unwrap();
        assert_eq!(groups.len(), 2);
        assert_eq!(groups[0].positions, [0, 1, 3, 4]);
        assert_eq!(groups[1].positions, [2]);
        assert!(one_record_properties(&read).is_none());
        assert_eq!(
            one_record_properties(&read.subset(&[3, 4])).unwrap()["k"],
            json!("x")
        );
    }

    #[test]
    fn a_missing_field_names_the_fields_there_are() {
        let read = points_with(Values::Integer(vec![1]), None, 1);
        let error = split(&read, "district", "in.csv").unwrap_err().to_string();
        assert!(
            error.contains("in.csv: --group-by district: no such field (the input has k)"),
            "{error}"
        );
        let bare = InputPoints::new(vec![[0.0, 0.0]]);
        let error = split(&bare, "k", "in.txt").unwrap_err().to_string();
        assert!(error.contains("no attributes"), "{error}");
    }
}
