//! Attributes of input points: a table with one row per record (a GeoJSON feature, a
//! shapefile shape, a CSV line, a LAS point) and one column per field, and the record each
//! point belongs to.
//!
//! ```
//! use outliner::io::attributes::{Attributes, Field, Values};
//! use serde_json::json;
//! // Two features, the first with two points, the second with one.
//! let table = Attributes {
//!     fields: vec![
//!         Field { name: "district".into(), values: Values::Text(vec!["north".into(), "south".into()]) },
//!         Field { name: "id".into(), values: Values::Integer(vec![7, 9]) },
//!     ],
//!     record_of: Some(vec![0, 0, 1]),
//! };
//! assert_eq!(table.record(2), 1);
//! assert_eq!(table.field("district").unwrap().value(table.record(1)), json!("north"));
//! assert_eq!(table.value("id", 2), Some(json!(9)));
//! assert_eq!(table.len_records(), 2);
//! ```

use serde_json::Value;

/// One value per record for each field, and the record of each point.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Attributes {
    /// The fields, in the input's order; every field has one value per record.
    pub fields: Vec<Field>,
    /// The record of each point; `None` when point `i` is record `i` (LAS, CSV).
    pub record_of: Option<Vec<u32>>,
}

/// A named column.
#[derive(Debug, Clone, PartialEq)]
pub struct Field {
    /// The name, as the input spells it.
    pub name: String,
    /// One value per record.
    pub values: Values,
}

/// A column's values, typed where the input types them.
#[derive(Debug, Clone, PartialEq)]
pub enum Values {
    /// Whole numbers (LAS classification and point source id, DBF numeric fields without
    /// decimals).
    Integer(Vec<i64>),
    /// Numbers.
    Number(Vec<f64>),
    /// Strings.
    Text(Vec<String>),
    /// Any JSON value, `null` where a record has none (GeoJSON properties, mixed columns).
    Json(Vec<Value>),
}

impl Values {
    /// A column of an untyped input (a CSV column) typed by its values: whole numbers if
    /// every value is one, numbers as written (whole ones as integers) and `null` for empty
    /// fields if every other value is a finite number, else text. A number
    /// written with a leading zero (`007`, a code rather than a count) makes the column
    /// text, so that codes keep their digits.
    ///
    /// ```
    /// use outliner::io::attributes::Values;
    /// let text = |v: &[&str]| v.iter().map(|s| s.to_string()).collect::<Vec<_>>();
    /// assert_eq!(Values::from_text(text(&["10", "2"])), Values::Integer(vec![10, 2]));
    /// assert_eq!(
    ///     Values::from_text(text(&["1.5", "2"])),
    ///     Values::Json(vec![serde_json::json!(1.5), serde_json::json!(2)])
    /// );
    /// assert_eq!(
    ///     Values::from_text(text(&["3", ""])),
    ///     Values::Json(vec![serde_json::json!(3), serde_json::Value::Null])
    /// );
    /// assert_eq!(Values::from_text(text(&["007", "12"])), Values::Text(text(&["007", "12"])));
    /// assert_eq!(Values::from_text(text(&["north", "2"])), Values::Text(text(&["north", "2"])));
    /// ```
    pub fn from_text(values: Vec<String>) -> Values {
        let numeric = |v: &String| v.is_empty() || number(v).is_some();
        if values.is_empty() || values.iter().all(String::is_empty) || !values.iter().all(numeric) {
            return Values::Text(values);
        }
        if let Some(integers) = values.iter().map(|v| v.parse::<i64>().ok()).collect() {
            return Values::Integer(integers);
        }
        Values::Json(
            values
                .iter()
                .map(|v| number(v).map_or(Value::Null, |x| integral(v).unwrap_or(x.into())))
                .collect(),
        )
    }

    /// The number of records.
    ///
    /// ```
    /// assert_eq!(outliner::io::attributes::Values::Number(vec![1.5, 2.0]).len(), 2);
    /// ```
    pub fn len(&self) -> usize {
        match self {
            Values::Integer(v) => v.len(),
            Values::Number(v) => v.len(),
            Values::Text(v) => v.len(),
            Values::Json(v) => v.len(),
        }
    }

    /// Whether there are no records.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

impl Field {
    /// The value of `record` as JSON (`null` past the end); a number that is not finite
    /// is `null` too, as JSON has no such numbers.
    ///
    /// ```
    /// use outliner::io::attributes::{Field, Values};
    /// let f = Field { name: "h".into(), values: Values::Number(vec![2.5]) };
    /// assert_eq!(f.value(0), serde_json::json!(2.5));
    /// assert_eq!(f.value(1), serde_json::Value::Null);
    /// ```
    pub fn value(&self, record: usize) -> Value {
        match &self.values {
            Values::Integer(v) => v.get(record).map_or(Value::Null, |&x| Value::from(x)),
            Values::Number(v) => v.get(record).map_or(Value::Null, |&x| Value::from(x)),
            Values::Text(v) => v
                .get(record)
                .map_or(Value::Null, |x| Value::from(x.as_str())),
            Values::Json(v) => v.get(record).cloned().unwrap_or(Value::Null),
        }
    }
}

impl Attributes {
    /// Whether there are no fields.
    ///
    /// ```
    /// assert!(outliner::io::attributes::Attributes::default().is_empty());
    /// ```
    pub fn is_empty(&self) -> bool {
        self.fields.is_empty()
    }

    /// The number of records (0 without fields).
    pub fn len_records(&self) -> usize {
        self.fields.first().map_or(0, |f| f.values.len())
    }

    /// The field called `name` (exactly as the input spells it).
    pub fn field(&self, name: &str) -> Option<&Field> {
        self.fields.iter().find(|f| f.name == name)
    }

    /// The record of point `point`.
    pub fn record(&self, point: usize) -> usize {
        match &self.record_of {
            Some(records) => records.get(point).map_or(point, |&r| r as usize),
            None => point,
        }
    }

    /// The value of field `name` for point `point`, or `None` when there is no such field.
    pub fn value(&self, name: &str, point: usize) -> Option<Value> {
        Some(self.field(name)?.value(self.record(point)))
    }

    /// Keeps the rows of the points `kept` (indices into the old points, increasing), so
    /// that the table follows a filter of the points: point `k` of the result is point
    /// `kept[k]` before.
    ///
    /// ```
    /// use outliner::io::attributes::{Attributes, Field, Values};
    /// let mut t = Attributes {
    ///     fields: vec![Field { name: "c".into(), values: Values::Integer(vec![2, 6, 6]) }],
    ///     record_of: None,
    /// };
    /// t.retain_points(&[1, 2]);
    /// assert_eq!(t.fields[0].values, Values::Integer(vec![6, 6]));
    /// ```
    pub fn retain_points(&mut self, kept: &[usize]) {
        match &mut self.record_of {
            Some(records) => {
                *records = kept
                    .iter()
                    .map(|&i| records.get(i).copied().unwrap_or(0))
                    .collect();
            }
            None => {
                for field in &mut self.fields {
                    field.values = pick(&field.values, kept);
                }
            }
        }
    }

    /// The table of the points `kept` (indices into the points, increasing): point `k` of
    /// the result is point `kept[k]` here, and only the records they belong to are kept.
    ///
    /// ```
    /// use outliner::io::attributes::{Attributes, Field, Values};
    /// let t = Attributes {
    ///     fields: vec![Field { name: "d".into(), values: Values::Integer(vec![1, 2, 3]) }],
    ///     record_of: Some(vec![0, 0, 1, 2, 2]),
    /// };
    /// let part = t.subset(&[3, 4]);
    /// assert_eq!(part.fields[0].values, Values::Integer(vec![3]));
    /// assert_eq!(part.record_of, Some(vec![0, 0]));
    /// ```
    pub fn subset(&self, kept: &[usize]) -> Attributes {
        let Some(records) = &self.record_of else {
            // Point i is record i: the rows of the kept points, without copying the others.
            return Attributes {
                fields: self.fields_of(kept),
                record_of: None,
            };
        };
        let mut renumbered = std::collections::HashMap::new();
        let mut old_records = Vec::new();
        let record_of = kept
            .iter()
            .map(|&i| {
                let old = records.get(i).copied().unwrap_or(0);
                *renumbered.entry(old).or_insert_with(|| {
                    old_records.push(old as usize);
                    u32::try_from(old_records.len() - 1).unwrap_or(u32::MAX)
                })
            })
            .collect();
        Attributes {
            fields: self.fields_of(&old_records),
            record_of: Some(record_of),
        }
    }

    /// Every field with the rows `records` only.
    fn fields_of(&self, records: &[usize]) -> Vec<Field> {
        self.fields
            .iter()
            .map(|f| Field {
                name: f.name.clone(),
                values: pick(&f.values, records),
            })
            .collect()
    }
}

/// The finite number `text` writes, unless it has a leading zero (`007`, `-01`).
fn number(text: &str) -> Option<f64> {
    let digits = text.trim_start_matches(['-', '+']);
    let leading_zero = digits.len() > 1 && digits.starts_with('0') && !digits.starts_with("0.");
    let looks_numeric = digits.starts_with(|c: char| c.is_ascii_digit() || c == '.');
    if leading_zero || !looks_numeric {
        return None;
    }
    text.parse::<f64>().ok().filter(|x| x.is_finite())
}

/// `text` as a JSON integer, if it writes one.
fn integral(text: &str) -> Option<Value> {
    text.parse::<i64>().ok().map(Value::from)
}

/// The rows `kept` of `values`.
fn pick(values: &Values, kept: &[usize]) -> Values {
    fn rows<T: Clone>(v: &[T], kept: &[usize]) -> Vec<T> {
        kept.iter().filter_map(|&i| v.get(i).cloned()).collect()
    }
    match values {
        Values::Integer(v) => Values::Integer(rows(v, kept)),
        Values::Number(v) => Values::Number(rows(v, kept)),
        Values::Text(v) => Values::Text(rows(v, kept)),
        Values::Json(v) => Values::Json(rows(v, kept)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn records_follow_a_filter_of_the_points() {
        let mut t = Attributes {
            fields: vec![Field {
                name: "name".into(),
                values: Values::Json(vec![json!("a"), json!(null)]),
            }],
            record_of: Some(vec![0, 0, 1, 1]),
        };
        t.retain_points(&[1, 3]);
        assert_eq!(t.record_of, Some(vec![0, 1]));
        assert_eq!(t.value("name", 0), Some(json!("a")));
        assert_eq!(t.value("name", 1), Some(Value::Null));
        assert_eq!(t.value("nope", 0), None);
    }

    #[test]
    fn non_finite_numbers_are_null() {
        let f = Field {
            name: "x".into(),
            values: Values::Number(vec![f64::NAN]),
        };
        assert_eq!(f.value(0), Value::Null);
    }
}
