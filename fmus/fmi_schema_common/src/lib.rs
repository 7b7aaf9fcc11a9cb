//! The `modelDescription.xml` elements FMI 2.0 and FMI 3.0 share, described once.
//!
//! FMI 3.0 kept `<UnitDefinitions>` (with `<BaseUnit>`), `<LogCategories>`,
//! `<DefaultExperiment>` and the `variability` and `initial` attribute values of FMI 2.0
//! unchanged, so `fmi2-schema` and `fmi3-schema` both re-export these types instead of each
//! declaring them (and the FMI 3.0 schema no longer depends on the FMI 2.0 one). The XML
//! reading and writing ([`from_xml`], [`to_xml`]: one serde mapping, indented, with the
//! declaration) is shared the same way; each schema wraps its errors in its own type, which
//! names its version. `export-core` builds the shared elements from a unit's table for both
//! exporters.
#![forbid(unsafe_code)]

use serde::{Deserialize, Serialize, de::DeserializeOwned};

/// Parse an XML text into a schema type (`fmiModelDescription` of either version).
pub fn from_xml<T: DeserializeOwned>(xml: &str) -> Result<T, quick_xml::DeError> {
    quick_xml::de::from_str(xml)
}

/// Write a schema type as an indented XML document with the declaration.
pub fn to_xml<T: Serialize>(value: &T) -> Result<String, quick_xml::SeError> {
    let mut body = String::new();
    let mut ser = quick_xml::se::Serializer::new(&mut body);
    ser.indent(' ', 2);
    value.serialize(ser)?;
    Ok(format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{body}\n"
    ))
}

/// When a variable may change (`variability`; FMI 2.0 and 3.0 name the same five).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum Variability {
    /// Never changes.
    Constant,
    /// Fixed after initialization.
    Fixed,
    /// May be changed between steps by the environment (at event instants).
    Tunable,
    /// Changes only at events.
    Discrete,
    /// May change at any time.
    Continuous,
}

/// How the start value is to be interpreted (`initial`, the same in FMI 2.0 and 3.0).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum Initial {
    /// The start value is the initial value.
    Exact,
    /// The start value is a guess the FMU may change during initialization.
    Approx,
    /// The FMU computes the initial value; no start value is given.
    Calculated,
}

/// `Display` of attribute-value enums as the XML writes them (`fixed`, `calculated` …), for
/// messages: `xml_names! { Type { Variant => "name", … } … }` (both schemas use it).
#[macro_export]
macro_rules! xml_names {
    ($($type:ident { $($variant:ident => $name:literal),* })*) => {$(
        impl std::fmt::Display for $type {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str(match self { $($type::$variant => $name),* })
            }
        }
    )*};
}

xml_names! {
    Variability {
        Constant => "constant", Fixed => "fixed", Tunable => "tunable",
        Discrete => "discrete", Continuous => "continuous"
    }
    Initial { Exact => "exact", Approx => "approx", Calculated => "calculated" }
}

/// Declare XML element types, one line a field, for quick-xml's serde mapping (`@name` an
/// attribute, other names child elements, `$value` the children by their element names):
/// `attr` a required attribute, `opt_attr` an optional one (`Option`, not written when
/// `None`), `default_attr` one that reads as the type's default when absent, `child`, `opt`
/// and `list` a required, optional and repeated child element, `opt_list` a repeated one not
/// written when empty, `refused` a child read only to be refused (never written), `types` the
/// five typed children of SSP 1.0 (`Real` … `Enumeration`) with their prefixed names. A child
/// takes one name, or two: the prefixed name it is written with and the local name it is read
/// by (SSP). Every type derives the same traits, so the serde attributes the mapping needs are
/// written once, here, for the FMI 2.0, FMI 3.0 and SSP schemas.
#[macro_export]
macro_rules! elements {
    ($($(#[$meta:meta])* pub struct $name:ident { $($body:tt)* })*) => {
        $($crate::elements!(@field [$(#[$meta])*] $name [] $($body)*);)*
    };
    (@field [$($meta:tt)*] $name:ident [$($out:tt)*]) => {
        #[derive(Debug, Clone, Default, PartialEq, ::serde::Serialize, ::serde::Deserialize)]
        $($meta)*
        pub struct $name { $($out)* }
    };
    (@field $meta:tt $name:ident [$($out:tt)*] $(#[$a:meta])*
        attr $f:ident: $t:ty = $xml:literal, $($rest:tt)*) => {
        $crate::elements!(@field $meta $name [$($out)* $(#[$a])*
            #[serde(rename = $xml)] pub $f: $t,] $($rest)*);
    };
    (@field $meta:tt $name:ident [$($out:tt)*] $(#[$a:meta])*
        default_attr $f:ident: $t:ty = $xml:literal, $($rest:tt)*) => {
        $crate::elements!(@field $meta $name [$($out)* $(#[$a])*
            #[serde(rename = $xml, default)] pub $f: $t,] $($rest)*);
    };
    (@field $meta:tt $name:ident [$($out:tt)*] $(#[$a:meta])*
        opt_attr $f:ident: $t:ty = $xml:literal, $($rest:tt)*) => {
        $crate::elements!(@field $meta $name [$($out)* $(#[$a])*
            #[serde(rename = $xml, default, skip_serializing_if = "Option::is_none")]
            pub $f: Option<$t>,] $($rest)*);
    };
    (@field $meta:tt $name:ident [$($out:tt)*] $(#[$a:meta])*
        child $f:ident: $t:ty = $ser:literal $de:literal, $($rest:tt)*) => {
        $crate::elements!(@field $meta $name [$($out)* $(#[$a])*
            #[serde(rename(serialize = $ser, deserialize = $de))] pub $f: $t,] $($rest)*);
    };
    (@field $meta:tt $name:ident [$($out:tt)*] $(#[$a:meta])*
        child $f:ident: $t:ty = $xml:literal, $($rest:tt)*) => {
        $crate::elements!(@field $meta $name [$($out)* $(#[$a])*
            #[serde(rename = $xml)] pub $f: $t,] $($rest)*);
    };
    (@field $meta:tt $name:ident [$($out:tt)*] $(#[$a:meta])*
        opt $f:ident: $t:ty = $ser:literal $de:literal, $($rest:tt)*) => {
        $crate::elements!(@field $meta $name [$($out)* $(#[$a])*
            #[serde(rename(serialize = $ser, deserialize = $de), default,
                skip_serializing_if = "Option::is_none")]
            pub $f: Option<$t>,] $($rest)*);
    };
    (@field $meta:tt $name:ident [$($out:tt)*] $(#[$a:meta])*
        opt $f:ident: $t:ty = $xml:literal, $($rest:tt)*) => {
        $crate::elements!(@field $meta $name [$($out)* $(#[$a])*
            #[serde(rename = $xml, default, skip_serializing_if = "Option::is_none")]
            pub $f: Option<$t>,] $($rest)*);
    };
    (@field $meta:tt $name:ident [$($out:tt)*] $(#[$a:meta])*
        list $f:ident: $t:ty = $ser:literal $de:literal, $($rest:tt)*) => {
        $crate::elements!(@field $meta $name [$($out)* $(#[$a])*
            #[serde(rename(serialize = $ser, deserialize = $de), default)]
            pub $f: Vec<$t>,] $($rest)*);
    };
    (@field $meta:tt $name:ident [$($out:tt)*] $(#[$a:meta])*
        list $f:ident: $t:ty = $xml:literal, $($rest:tt)*) => {
        $crate::elements!(@field $meta $name [$($out)* $(#[$a])*
            #[serde(rename = $xml, default)] pub $f: Vec<$t>,] $($rest)*);
    };
    (@field $meta:tt $name:ident [$($out:tt)*] $(#[$a:meta])*
        opt_list $f:ident: $t:ty = $xml:literal, $($rest:tt)*) => {
        $crate::elements!(@field $meta $name [$($out)* $(#[$a])*
            #[serde(rename = $xml, default, skip_serializing_if = "Vec::is_empty")]
            pub $f: Vec<$t>,] $($rest)*);
    };
    (@field $meta:tt $name:ident [$($out:tt)*] $(#[$a:meta])*
        refused $f:ident: $t:ty = $ser:literal $de:literal, $($rest:tt)*) => {
        $crate::elements!(@field $meta $name [$($out)* $(#[$a])*
            #[serde(rename(serialize = $ser, deserialize = $de), default, skip_serializing)]
            pub $f: $t,] $($rest)*);
    };
    (@field $meta:tt $name:ident [$($out:tt)*]
        types $t:ty = [$real:literal $integer:literal $boolean:literal $string:literal
            $enumeration:literal], $($rest:tt)*) => {
        $crate::elements!(@field $meta $name [$($out)*]
            #[doc = concat!("`<", $real, ">`.")] opt real: $t = $real "Real",
            #[doc = concat!("`<", $integer, ">`.")] opt integer: $t = $integer "Integer",
            #[doc = concat!("`<", $boolean, ">`.")] opt boolean: $t = $boolean "Boolean",
            #[doc = concat!("`<", $string, ">`.")] opt string: $t = $string "String",
            #[doc = concat!("`<", $enumeration, ">`.")]
            opt enumeration: $t = $enumeration "Enumeration",
            $($rest)*);
    };
}

elements! {
    /// `<UnitDefinitions>`.
    pub struct UnitDefinitions {
        /// The units.
        list units: Unit = "Unit",
    }

    /// `<Unit>` with its SI base-unit exponents.
    pub struct Unit {
        /// Unit name as used in `Real/@unit`.
        attr name: String = "@name",
        /// Exponents of the SI base units.
        opt base_unit: BaseUnit = "BaseUnit",
    }

    /// `<BaseUnit>`: value in SI = factor · value + offset, with the given exponents.
    pub struct BaseUnit {
        /// Kilogram exponent.
        opt_attr kg: i32 = "@kg",
        /// Metre exponent.
        opt_attr m: i32 = "@m",
        /// Second exponent.
        opt_attr s: i32 = "@s",
        /// Ampere exponent.
        opt_attr ampere: i32 = "@A",
        /// Kelvin exponent.
        opt_attr kelvin: i32 = "@K",
        /// Mole exponent.
        opt_attr mol: i32 = "@mol",
        /// Candela exponent.
        opt_attr cd: i32 = "@cd",
        /// Radian exponent.
        opt_attr rad: i32 = "@rad",
        /// Scale factor to SI.
        opt_attr factor: f64 = "@factor",
        /// Offset to SI.
        opt_attr offset: f64 = "@offset",
    }

    /// `<LogCategories>`.
    pub struct LogCategories {
        /// The categories.
        list categories: Category = "Category",
    }

    /// `<Category>`.
    pub struct Category {
        /// Category name.
        attr name: String = "@name",
        /// What is logged under it.
        opt_attr description: String = "@description",
    }

    /// `<DefaultExperiment>`.
    pub struct DefaultExperiment {
        /// Start time (s).
        opt_attr start_time: f64 = "@startTime",
        /// Stop time (s).
        opt_attr stop_time: f64 = "@stopTime",
        /// Relative tolerance.
        opt_attr tolerance: f64 = "@tolerance",
        /// Suggested communication step (s).
        opt_attr step_size: f64 = "@stepSize",
    }
}

impl LogCategories {
    /// The names of the categories of an optional `<LogCategories>`, in order.
    pub fn names(categories: &Option<Self>) -> impl Iterator<Item = &str> {
        categories
            .iter()
            .flat_map(|l| &l.categories)
            .map(|c| c.name.as_str())
    }
}
