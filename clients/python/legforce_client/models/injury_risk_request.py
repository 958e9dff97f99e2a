from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.population import Population
    from ..models.risk_case import RiskCase


T = TypeVar("T", bound="InjuryRiskRequest")


@_attrs_define
class InjuryRiskRequest:
    """Injury risk for FE cases (`legforce injury-risk`, `POST /v1/injury-risk`).

    Attributes:
        cases (list[RiskCase]):
        population (None | Population | Unset):
    """

    cases: list[RiskCase]
    population: None | Population | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.population import Population  # noqa: PLC0415

        cases = []
        for cases_item_data in self.cases:
            cases_item = cases_item_data.to_dict()
            cases.append(cases_item)

        population: dict[str, Any] | None | Unset
        if isinstance(self.population, Unset):
            population = UNSET
        elif isinstance(self.population, Population):
            population = self.population.to_dict()
        else:
            population = self.population

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "cases": cases,
            }
        )
        if population is not UNSET:
            field_dict["population"] = population

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.population import Population  # noqa: PLC0415
        from ..models.risk_case import RiskCase  # noqa: PLC0415

        d = dict(src_dict)
        cases = []
        _cases = d.pop("cases")
        for cases_item_data in _cases:
            cases_item = RiskCase.from_dict(cases_item_data)

            cases.append(cases_item)

        def _parse_population(data: object) -> None | Population | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                population_type_1 = Population.from_dict(data)

                return population_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Population | Unset, data)

        population = _parse_population(d.pop("population", UNSET))

        injury_risk_request = cls(
            cases=cases,
            population=population,
        )

        return injury_risk_request
