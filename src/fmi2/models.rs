//! The models this library serves, listed once: the boundary tells instances apart by their
//! mark and `fmi2Instantiate` picks a model by its GUID, both over this list. A new model is
//! one entry here (and its module beside `quarter_car/` and `vehicle_body.rs`).

use crate::contract::Contract;

/// Expands `$then!([the models] ...)`: the one list of the models.
macro_rules! with_model_list {
    ($then:ident ! ($($args:tt)*)) => {
        $crate::fmi2::models::$then!(
            [
                $crate::fmi2::quarter_car::QuarterCar,
                $crate::fmi2::vehicle_body::VehicleBody
            ]
            $($args)*
        )
    };
}
pub(crate) use with_model_list;

/// `$found` with the type `$M` bound to the first model for which `$cond` holds, else
/// `$other`: resolved statically, one branch per model, so that each branch's calls are direct.
macro_rules! first_model_where {
    ($M:ident : $cond:expr => $found:expr ; else $other:expr) => {
        $crate::fmi2::models::with_model_list!(first_model_in!($M : $cond => $found ; else $other))
    };
}
pub(crate) use first_model_where;

/// [`first_model_where!`] over an explicit list.
macro_rules! first_model_in {
    ([$head:ty $(, $tail:ty)*] $M:ident : $cond:expr => $found:expr ; else $other:expr) => {{
        type $M = $head;
        if $cond {
            $found
        } else {
            $crate::fmi2::models::first_model_in!(
                [$($tail),*] $M : $cond => $found ; else $other
            )
        }
    }};
    ([] $M:ident : $cond:expr => $found:expr ; else $other:expr) => {
        $other
    };
}
pub(crate) use first_model_in;

/// The contracts of the models in a list.
macro_rules! contracts_in {
    ([$($model:ty),*]) => {
        [$(<$model as $crate::fmi2::model::Model>::CONTRACT),*]
    };
}
pub(crate) use contracts_in;

/// Every model's contract, in the order of the list.
pub const CONTRACTS: &[&Contract] = &with_model_list!(contracts_in!());

/// The models and their GUIDs, for messages: "QuarterCar {…}, VehicleBody {…}".
pub fn model_guids() -> String {
    CONTRACTS
        .iter()
        .map(|c| format!("{} {}", c.model_identifier, c.guid))
        .collect::<Vec<_>>()
        .join(", ")
}
