from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.case_risk import CaseRisk
    from ..models.equations import Equations
    from ..models.population import Population


T = TypeVar("T", bound="InjuryRiskResponse")


@_attrs_define
class InjuryRiskResponse:
    """
    Attributes:
        cases (list[CaseRisk]):
        equations (Equations): Which curve each risk comes from.
        population (Population): The population the curves are read for; absent fields take the study's values.
    """

    cases: list[CaseRisk]
    equations: Equations
    population: Population
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        cases = []
        for cases_item_data in self.cases:
            cases_item = cases_item_data.to_dict()
            cases.append(cases_item)

        equations = self.equations.to_dict()

        population = self.population.to_dict()

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "cases": cases,
                "equations": equations,
                "population": population,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.case_risk import CaseRisk  # noqa: PLC0415
        from ..models.equations import Equations  # noqa: PLC0415
        from ..models.population import Population  # noqa: PLC0415

        d = dict(src_dict)
        cases = []
        _cases = d.pop("cases")
        for cases_item_data in _cases:
            cases_item = CaseRisk.from_dict(cases_item_data)

            cases.append(cases_item)

        equations = Equations.from_dict(d.pop("equations"))

        population = Population.from_dict(d.pop("population"))

        injury_risk_response = cls(
            cases=cases,
            equations=equations,
            population=population,
        )

        injury_risk_response.additional_properties = d
        return injury_risk_response

    @property
    def additional_keys(self) -> list[str]:
        return list(self.additional_properties.keys())

    def __getitem__(self, key: str) -> Any:
        return self.additional_properties[key]

    def __setitem__(self, key: str, value: Any) -> None:
        self.additional_properties[key] = value

    def __delitem__(self, key: str) -> None:
        del self.additional_properties[key]

    def __contains__(self, key: str) -> bool:
        return key in self.additional_properties
