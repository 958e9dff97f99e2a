from http import HTTPStatus
from typing import Any

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.load_case_request import LoadCaseRequest
from ...models.prediction import Prediction
from ...models.prediction_fields import PredictionFields
from ...models.problem import Problem
from ...models.task_request import TaskRequest
from ...types import UNSET, Response, Unset


def _get_kwargs(
    *,
    body: LoadCaseRequest | TaskRequest,
    fields: str | Unset = UNSET,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}

    params: dict[str, Any] = {}

    params["fields"] = fields

    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/v1/predictions",
        "params": params,
    }

    if isinstance(body, TaskRequest):
        _kwargs["json"] = body.to_dict()
    else:
        _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> Prediction | PredictionFields | Problem | None:
    if response.status_code == 200:

        def _parse_response_200(data: object) -> Prediction | PredictionFields:
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_prediction_answer_type_0 = Prediction.from_dict(data)

                return componentsschemas_prediction_answer_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            if not isinstance(data, dict):
                raise TypeError()
            componentsschemas_prediction_answer_type_1 = PredictionFields.from_dict(data)

            return componentsschemas_prediction_answer_type_1

        response_200 = _parse_response_200(response.json())

        return response_200

    if response.status_code == 400:
        response_400 = Problem.from_dict(response.json())

        return response_400

    if response.status_code == 401:
        response_401 = Problem.from_dict(response.json())

        return response_401

    if response.status_code == 403:
        response_403 = Problem.from_dict(response.json())

        return response_403

    if response.status_code == 413:
        response_413 = Problem.from_dict(response.json())

        return response_413

    if response.status_code == 415:
        response_415 = Problem.from_dict(response.json())

        return response_415

    if response.status_code == 422:
        response_422 = Problem.from_dict(response.json())

        return response_422

    if response.status_code == 500:
        response_500 = Problem.from_dict(response.json())

        return response_500

    if response.status_code == 503:
        response_503 = Problem.from_dict(response.json())

        return response_503

    if client.raise_on_unexpected_status:
        raise errors.UnexpectedStatus(response.status_code, response.content)
    else:
        return None


def _build_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> Response[Prediction | PredictionFields | Problem]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    *,
    client: AuthenticatedClient,
    body: LoadCaseRequest | TaskRequest,
    fields: str | Unset = UNSET,
) -> Response[Prediction | PredictionFields | Problem]:
    """Muscle forces for one braking or bracing posture

     Muscle forces for one braking or bracing posture: predict_value's request, or
    `subject_id` with `"profile": "current"` (or a version number) in place of
    `subject` and `strength`; then the answer also has
    `profile_used: {subject_id, profile_id, version}`. With `subject_id`, `session_id`
    and `trial` (and `emg_use`), the stored session's EMG for that trial is used, and
    `emg.session` says which.
    With `?fields=max_activation,muscles.force_N` (the names of a batch's `fields`,
    comma-separated), only those parts: a PredictionFields.

    Args:
        fields (str | Unset):
        body (LoadCaseRequest | TaskRequest): A prediction request: a task request (`task`, with
            `posture` and `pedal`) or a
            generic load case (`loads`, with `posture`). Cross-field rules the schema does
            not state: `subject_id` goes with `profile` and without `subject` and
            `strength` (service only); `power` only with the polynomial criterion;
            `seat_friction` and `seat_point_fraction` only with the seat (`"seat": "thigh"`,
            the tasks' default); `emg_use` with `emg` and only with it (or, service only,
            `session_id` with `trial` and `subject_id`, in place of `emg`), `"emg_use": "track"`
            only with the minmax criterion; `bounds`
            only for legs solved, upper not below lower; a model posture for every leg
            solved; a posture within the model's coordinate ranges after mapping; load
            points, forces and moments within their magnitudes. A load that no pulling
            muscle forces can balance (at extreme postures the moment arms do not span the
            demand) or that upper activation bounds forbid answers 422 with field
            `(problem)`, naming the coordinates in conflict.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Prediction | PredictionFields | Problem]
    """

    kwargs = _get_kwargs(
        body=body,
        fields=fields,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    *,
    client: AuthenticatedClient,
    body: LoadCaseRequest | TaskRequest,
    fields: str | Unset = UNSET,
) -> Prediction | PredictionFields | Problem | None:
    """Muscle forces for one braking or bracing posture

     Muscle forces for one braking or bracing posture: predict_value's request, or
    `subject_id` with `"profile": "current"` (or a version number) in place of
    `subject` and `strength`; then the answer also has
    `profile_used: {subject_id, profile_id, version}`. With `subject_id`, `session_id`
    and `trial` (and `emg_use`), the stored session's EMG for that trial is used, and
    `emg.session` says which.
    With `?fields=max_activation,muscles.force_N` (the names of a batch's `fields`,
    comma-separated), only those parts: a PredictionFields.

    Args:
        fields (str | Unset):
        body (LoadCaseRequest | TaskRequest): A prediction request: a task request (`task`, with
            `posture` and `pedal`) or a
            generic load case (`loads`, with `posture`). Cross-field rules the schema does
            not state: `subject_id` goes with `profile` and without `subject` and
            `strength` (service only); `power` only with the polynomial criterion;
            `seat_friction` and `seat_point_fraction` only with the seat (`"seat": "thigh"`,
            the tasks' default); `emg_use` with `emg` and only with it (or, service only,
            `session_id` with `trial` and `subject_id`, in place of `emg`), `"emg_use": "track"`
            only with the minmax criterion; `bounds`
            only for legs solved, upper not below lower; a model posture for every leg
            solved; a posture within the model's coordinate ranges after mapping; load
            points, forces and moments within their magnitudes. A load that no pulling
            muscle forces can balance (at extreme postures the moment arms do not span the
            demand) or that upper activation bounds forbid answers 422 with field
            `(problem)`, naming the coordinates in conflict.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Prediction | PredictionFields | Problem
    """

    return sync_detailed(
        client=client,
        body=body,
        fields=fields,
    ).parsed


async def asyncio_detailed(
    *,
    client: AuthenticatedClient,
    body: LoadCaseRequest | TaskRequest,
    fields: str | Unset = UNSET,
) -> Response[Prediction | PredictionFields | Problem]:
    """Muscle forces for one braking or bracing posture

     Muscle forces for one braking or bracing posture: predict_value's request, or
    `subject_id` with `"profile": "current"` (or a version number) in place of
    `subject` and `strength`; then the answer also has
    `profile_used: {subject_id, profile_id, version}`. With `subject_id`, `session_id`
    and `trial` (and `emg_use`), the stored session's EMG for that trial is used, and
    `emg.session` says which.
    With `?fields=max_activation,muscles.force_N` (the names of a batch's `fields`,
    comma-separated), only those parts: a PredictionFields.

    Args:
        fields (str | Unset):
        body (LoadCaseRequest | TaskRequest): A prediction request: a task request (`task`, with
            `posture` and `pedal`) or a
            generic load case (`loads`, with `posture`). Cross-field rules the schema does
            not state: `subject_id` goes with `profile` and without `subject` and
            `strength` (service only); `power` only with the polynomial criterion;
            `seat_friction` and `seat_point_fraction` only with the seat (`"seat": "thigh"`,
            the tasks' default); `emg_use` with `emg` and only with it (or, service only,
            `session_id` with `trial` and `subject_id`, in place of `emg`), `"emg_use": "track"`
            only with the minmax criterion; `bounds`
            only for legs solved, upper not below lower; a model posture for every leg
            solved; a posture within the model's coordinate ranges after mapping; load
            points, forces and moments within their magnitudes. A load that no pulling
            muscle forces can balance (at extreme postures the moment arms do not span the
            demand) or that upper activation bounds forbid answers 422 with field
            `(problem)`, naming the coordinates in conflict.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Prediction | PredictionFields | Problem]
    """

    kwargs = _get_kwargs(
        body=body,
        fields=fields,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    *,
    client: AuthenticatedClient,
    body: LoadCaseRequest | TaskRequest,
    fields: str | Unset = UNSET,
) -> Prediction | PredictionFields | Problem | None:
    """Muscle forces for one braking or bracing posture

     Muscle forces for one braking or bracing posture: predict_value's request, or
    `subject_id` with `"profile": "current"` (or a version number) in place of
    `subject` and `strength`; then the answer also has
    `profile_used: {subject_id, profile_id, version}`. With `subject_id`, `session_id`
    and `trial` (and `emg_use`), the stored session's EMG for that trial is used, and
    `emg.session` says which.
    With `?fields=max_activation,muscles.force_N` (the names of a batch's `fields`,
    comma-separated), only those parts: a PredictionFields.

    Args:
        fields (str | Unset):
        body (LoadCaseRequest | TaskRequest): A prediction request: a task request (`task`, with
            `posture` and `pedal`) or a
            generic load case (`loads`, with `posture`). Cross-field rules the schema does
            not state: `subject_id` goes with `profile` and without `subject` and
            `strength` (service only); `power` only with the polynomial criterion;
            `seat_friction` and `seat_point_fraction` only with the seat (`"seat": "thigh"`,
            the tasks' default); `emg_use` with `emg` and only with it (or, service only,
            `session_id` with `trial` and `subject_id`, in place of `emg`), `"emg_use": "track"`
            only with the minmax criterion; `bounds`
            only for legs solved, upper not below lower; a model posture for every leg
            solved; a posture within the model's coordinate ranges after mapping; load
            points, forces and moments within their magnitudes. A load that no pulling
            muscle forces can balance (at extreme postures the moment arms do not span the
            demand) or that upper activation bounds forbid answers 422 with field
            `(problem)`, naming the coordinates in conflict.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Prediction | PredictionFields | Problem
    """

    return (
        await asyncio_detailed(
            client=client,
            body=body,
            fields=fields,
        )
    ).parsed
