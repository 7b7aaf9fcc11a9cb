//! An FMI 3.0 description seen through the FMI 2.0 types the master's system and plan use.
//!
//! The master wires, records and sets start values by value reference and base type; for
//! the FMI 3.0 types it imports (`Float64` as Real, `Int32` as Integer, `Boolean`) the FMI 2.0
//! description types carry everything it needs, so one view keeps the SSP reader, the plan
//! and the algorithms version-neutral. Variables of other FMI 3.0 types (`Float32`, `Int8`
//! … `UInt64`, `String`, `Binary`, `Clock`, arrays) are left out of the view and listed by
//! [`unsupported_variables`] (shown by `cosim inspect`); connecting one is then an "unknown
//! variable" error naming it.

use fmi2_schema as v2;
use fmi3_schema as v3;

/// The FMI 3.0 variables the view leaves out, as `name (Type)`.
pub fn unsupported_variables(md: &v3::ModelDescription) -> Vec<String> {
    md.variables()
        .iter()
        .filter(|v| {
            !matches!(
                v,
                v3::Variable::Float64(_) | v3::Variable::Int32(_) | v3::Variable::Boolean(_)
            ) || !is_scalar_start(v)
        })
        .map(|v| format!("{} ({})", v.attributes().name, v.type_name()))
        .collect()
}

/// A start value the view can carry: absent or one scalar (arrays list several).
fn is_scalar_start(v: &v3::Variable) -> bool {
    v.attributes()
        .start
        .as_deref()
        .is_none_or(|s| s.split_whitespace().count() == 1)
}

fn causality(c: v3::Causality) -> v2::Causality {
    match c {
        v3::Causality::Parameter | v3::Causality::StructuralParameter => v2::Causality::Parameter,
        v3::Causality::CalculatedParameter => v2::Causality::CalculatedParameter,
        v3::Causality::Input => v2::Causality::Input,
        v3::Causality::Output => v2::Causality::Output,
        v3::Causality::Local => v2::Causality::Local,
        v3::Causality::Independent => v2::Causality::Independent,
    }
}

/// One imported variable as an FMI 2.0 scalar variable, `None` if the view leaves it out.
fn scalar(v: &v3::Variable) -> Option<v2::ScalarVariable> {
    if !is_scalar_start(v) {
        return None;
    }
    let a = v.attributes();
    let start = a.start.as_deref();
    let mut sv = v2::ScalarVariable {
        name: a.name.clone(),
        value_reference: a.value_reference,
        description: a.description.clone(),
        causality: a.causality.map(causality),
        // The same types in both schemas (`fmi-schema-common`).
        variability: a.variability,
        initial: a.initial,
        real: None,
        integer: None,
        boolean: None,
        string: None,
        enumeration: None,
    };
    match v {
        v3::Variable::Float64(_) => {
            sv.real = Some(v2::RealType {
                unit: a.unit.clone(),
                min: a.min.as_deref().and_then(|s| s.parse().ok()),
                max: a.max.as_deref().and_then(|s| s.parse().ok()),
                start: start.and_then(|s| s.parse().ok()),
                ..v2::RealType::default()
            })
        }
        v3::Variable::Int32(_) => {
            sv.integer = Some(v2::IntegerType {
                min: a.min.as_deref().and_then(|s| s.parse().ok()),
                max: a.max.as_deref().and_then(|s| s.parse().ok()),
                start: start.and_then(|s| s.parse().ok()),
                ..v2::IntegerType::default()
            })
        }
        v3::Variable::Boolean(_) => {
            sv.boolean = Some(v2::BooleanType {
                start: start.map(|s| s == "true" || s == "1"),
                ..v2::BooleanType::default()
            })
        }
        _ => return None,
    }
    // FMI 3.0 defaults variability to `discrete` for non-float types, FMI 2.0 to
    // `continuous`: write it out so the view keeps the FMI 3.0 meaning.
    if sv.variability.is_none() && !matches!(v, v3::Variable::Float64(_)) {
        sv.variability = Some(v2::Variability::Discrete);
    }
    Some(sv)
}

/// The FMI 2.0 view of an FMI 3.0 description: same names, value references, units and
/// starts; `guid` holds the instantiation token, `fmi_version` stays `3.0`.
pub fn fmi2_view(md: &v3::ModelDescription) -> v2::ModelDescription {
    let variables: Vec<v2::ScalarVariable> = md.variables().iter().filter_map(scalar).collect();
    let index_of = |vr: u32| {
        variables
            .iter()
            .position(|v| v.value_reference == vr)
            .map(|i| v2::Unknown {
                index: i as u32 + 1,
                dependencies: None,
            })
    };
    let (mut outputs, mut initial_unknowns) = (Vec::new(), Vec::new());
    for entry in &md.model_structure.entries {
        match entry {
            v3::StructureEntry::Output(u) => outputs.extend(index_of(u.value_reference)),
            v3::StructureEntry::InitialUnknown(u) => {
                initial_unknowns.extend(index_of(u.value_reference))
            }
            _ => {}
        }
    }
    let co_simulation = md.co_simulation.as_ref().map(|cs| v2::CoSimulation {
        model_identifier: cs.model_identifier.clone(),
        needs_execution_tool: cs.needs_execution_tool,
        can_handle_variable_communication_step_size: cs.can_handle_variable_communication_step_size,
        max_output_derivative_order: cs.max_output_derivative_order,
        can_be_instantiated_only_once_per_process: cs.can_be_instantiated_only_once_per_process,
        can_get_and_set_fmu_state: cs.can_get_and_set_fmu_state,
        can_serialize_fmu_state: cs.can_serialize_fmu_state,
        provides_directional_derivative: cs.provides_directional_derivatives,
        ..v2::CoSimulation::default()
    });
    v2::ModelDescription {
        fmi_version: md.fmi_version.clone(),
        model_name: md.model_name.clone(),
        guid: md.instantiation_token.clone(),
        description: md.description.clone(),
        author: None,
        version: md.version.clone(),
        generation_tool: md.generation_tool.clone(),
        variable_naming_convention: md.variable_naming_convention.clone(),
        number_of_event_indicators: None,
        model_exchange: md.model_exchange.as_ref().map(|me| v2::ModelExchange {
            model_identifier: me.model_identifier.clone(),
        }),
        co_simulation,
        unit_definitions: md.unit_definitions.clone(),
        type_definitions: None,
        log_categories: md.log_categories.clone(),
        default_experiment: md.default_experiment.clone(),
        model_variables: v2::ModelVariables { variables },
        model_structure: v2::ModelStructure {
            outputs: (!outputs.is_empty()).then_some(v2::Unknowns { unknowns: outputs }),
            derivatives: None,
            initial_unknowns: (!initial_unknowns.is_empty()).then_some(v2::Unknowns {
                unknowns: initial_unknowns,
            }),
        },
    }
}
