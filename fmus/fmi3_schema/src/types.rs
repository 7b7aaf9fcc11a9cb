//! The FMI 3.0 elements an importer needs beyond a variable's attributes: array
//! `<Dimension>`s, the `<Start>` elements of String and Binary variables and the named types
//! of `<TypeDefinitions>` (an enumeration's items by name and value).

use fmi_schema_common::elements;
use serde::{Deserialize, Serialize};

elements! {
    /// `<Dimension>`: a fixed size (`start`) or the value reference of the structural
    /// parameter (or constant) that holds it.
    pub struct Dimension {
        /// Fixed size.
        opt_attr start: u64 = "@start",
        /// The variable holding the size.
        opt_attr value_reference: u32 = "@valueReference",
    }

    /// `<Start value=…>` of a String or Binary variable (Binary as hex text).
    pub struct StartValue {
        /// The value as written.
        attr value: String = "@value",
    }

    /// `<TypeDefinitions>`: the named types in document order.
    pub struct TypeDefinitions {
        /// One element per type, named by its kind.
        list types: TypeDefinition = "$value",
    }
}

/// A named type; only an enumeration's items are read beyond the name.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[allow(missing_docs)]
pub enum TypeDefinition {
    Float32Type(NamedType),
    Float64Type(NamedType),
    Int8Type(NamedType),
    UInt8Type(NamedType),
    Int16Type(NamedType),
    UInt16Type(NamedType),
    Int32Type(NamedType),
    UInt32Type(NamedType),
    Int64Type(NamedType),
    UInt64Type(NamedType),
    BooleanType(NamedType),
    StringType(NamedType),
    BinaryType(NamedType),
    EnumerationType(EnumerationType),
    ClockType(NamedType),
}

elements! {
    /// A type other than an enumeration: its name.
    pub struct NamedType {
        /// The name `declaredType` refers to.
        attr name: String = "@name",
    }

    /// `<EnumerationType>` with its items.
    pub struct EnumerationType {
        /// The name `declaredType` refers to.
        attr name: String = "@name",
        /// The items.
        list items: Item = "Item",
    }

    /// `<Item name=… value=…>`.
    pub struct Item {
        /// Item name.
        attr name: String = "@name",
        /// Its value (an `Int64`).
        attr value: i64 = "@value",
    }
}
