//! What the FMI 3.0 XSD types require of attribute values that serde reads as text: an
//! `fmiVersion` of the form `3.0` or `3.0.<patch>` (pre-releases such as `3.0-beta.2` follow
//! other schemas), and `start`, `min`, `max` values of their variable's type (a Boolean
//! `start="maybe"`, a Float64 `start="fast"` or an Int8 `start="300"` is refused). The
//! reader runs them on every description, so an importer never sees a value its own parser
//! would have to guess at.

use crate::{ModelDescription, SchemaError, Variable};

/// Check a parsed description; the error names the attribute, the variable and the value.
pub(crate) fn check(md: &ModelDescription) -> Result<(), SchemaError> {
    check_version(&md.fmi_version)?;
    for variable in md.variables() {
        let a = variable.attributes();
        for (attribute, text) in [("start", &a.start), ("min", &a.min), ("max", &a.max)] {
            let Some(text) = text else { continue };
            if attribute != "start" && !is_numeric(variable) {
                return Err(invalid(format!(
                    "{} {}: {attribute} = {text:?} on a type that has no {attribute}",
                    variable.type_name(),
                    a.name
                )));
            }
            // FMI 3.0 array starts list several values; each must be of the type.
            if let Some(bad) = text.split_ascii_whitespace().find(|v| !fits(variable, v)) {
                return Err(invalid(format!(
                    "{} {}: {attribute} value {bad:?} is not a {}",
                    variable.type_name(),
                    a.name,
                    variable.type_name()
                )));
            }
        }
    }
    Ok(())
}

fn invalid(message: String) -> SchemaError {
    SchemaError::Invalid(message)
}

/// `3.0` or `3.0.<digits>`.
fn check_version(version: &str) -> Result<(), SchemaError> {
    let ok = version == "3.0"
        || version
            .strip_prefix("3.0.")
            .is_some_and(|patch| !patch.is_empty() && patch.bytes().all(|b| b.is_ascii_digit()));
    if ok {
        Ok(())
    } else {
        Err(invalid(format!(
            "fmiVersion = {version:?} is not 3.0 or 3.0.<patch> (a pre-release or a later \
             version follows another schema)"
        )))
    }
}

fn is_numeric(v: &Variable) -> bool {
    !matches!(
        v,
        Variable::Boolean(_) | Variable::String(_) | Variable::Binary(_) | Variable::Clock(_)
    )
}

/// Does one value text fit the variable's type (`xs:boolean`, `xs:double`, the integer
/// ranges)? Strings, binaries and clocks take any text.
fn fits(v: &Variable, text: &str) -> bool {
    match v {
        Variable::Float32(_) | Variable::Float64(_) => text.parse::<f64>().is_ok(),
        Variable::Int8(_) => text.parse::<i8>().is_ok(),
        Variable::UInt8(_) => text.parse::<u8>().is_ok(),
        Variable::Int16(_) => text.parse::<i16>().is_ok(),
        Variable::UInt16(_) => text.parse::<u16>().is_ok(),
        Variable::Int32(_) | Variable::Enumeration(_) => text.parse::<i32>().is_ok(),
        Variable::UInt32(_) => text.parse::<u32>().is_ok(),
        Variable::Int64(_) => text.parse::<i64>().is_ok(),
        Variable::UInt64(_) => text.parse::<u64>().is_ok(),
        Variable::Boolean(_) => matches!(text, "true" | "false" | "1" | "0"),
        Variable::String(_) | Variable::Binary(_) | Variable::Clock(_) => true,
    }
}

#[cfg(test)]
mod tests {
    use crate::ModelDescription;

    fn description(version: &str, variable: &str) -> String {
        format!(
            r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="{version}" modelName="m" instantiationToken="t">
  <CoSimulation modelIdentifier="m"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent"/>
    {variable}
  </ModelVariables>
  <ModelStructure/>
</fmiModelDescription>"#
        )
    }

    fn reads(version: &str, variable: &str) -> Result<(), String> {
        ModelDescription::from_xml(&description(version, variable))
            .map(|_| ())
            .map_err(|e| e.to_string())
    }

    #[test]
    fn release_versions_read_and_pre_releases_are_refused() {
        assert_eq!(reads("3.0", ""), Ok(()));
        assert_eq!(reads("3.0.2", ""), Ok(()));
        for bad in ["3.0-beta.2", "3.0-rc.1", "3.1", "3", "3.0.", "3.0.x", "2.0"] {
            let error = reads(bad, "").unwrap_err();
            assert!(error.contains(&format!("fmiVersion = {bad:?}")), "{error}");
        }
    }

    #[test]
    fn start_values_must_be_of_their_type() {
        let boolean = |start: &str| {
            format!(
                r#"<Boolean name="b" valueReference="1" causality="parameter" variability="fixed" start="{start}"/>"#
            )
        };
        for good in ["true", "false", "1", "0"] {
            assert_eq!(reads("3.0", &boolean(good)), Ok(()));
        }
        let error = reads("3.0", &boolean("maybe")).unwrap_err();
        assert!(
            error.contains("Boolean b: start value \"maybe\""),
            "{error}"
        );
        let float = r#"<Float64 name="x" valueReference="1" causality="parameter" variability="fixed" start="fast"/>"#;
        assert!(reads("3.0", float).unwrap_err().contains("\"fast\""));
        let int8 = r#"<Int8 name="i" valueReference="1" causality="parameter" variability="fixed" start="300"/>"#;
        assert!(reads("3.0", int8).unwrap_err().contains("\"300\""));
        let array = r#"<Float64 name="a" valueReference="1" causality="parameter" variability="fixed" start="1 2 3e4"/>"#;
        assert_eq!(reads("3.0", array), Ok(()));
    }

    #[test]
    fn bounds_must_be_numbers_on_numeric_types() {
        let bounded = r#"<Int32 name="n" valueReference="1" causality="parameter" variability="fixed" min="1" max="1000" start="10"/>"#;
        assert_eq!(reads("3.0", bounded), Ok(()));
        let junk = r#"<Float64 name="x" valueReference="1" causality="parameter" variability="fixed" max="big" start="1"/>"#;
        assert!(
            reads("3.0", junk)
                .unwrap_err()
                .contains("max value \"big\"")
        );
        let boolean = r#"<Boolean name="b" valueReference="1" causality="parameter" variability="fixed" min="0" start="true"/>"#;
        assert!(reads("3.0", boolean).unwrap_err().contains("no min"));
    }
}
