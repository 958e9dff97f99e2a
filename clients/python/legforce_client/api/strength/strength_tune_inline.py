from http import HTTPStatus
from typing import Any

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.problem import Problem
from ...models.tuning_request import TuningRequest
from ...models.tuning_result import TuningResult
from ...types import Response


def _get_kwargs(
    *,
    body: TuningRequest,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/v1/strength-tuning",
    }

    _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Problem | TuningResult | None:
    if response.status_code == 200:
        response_200 = TuningResult.from_dict(response.json())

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
) -> Response[Problem | TuningResult]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    *,
    client: AuthenticatedClient,
    body: TuningRequest,
) -> Response[Problem | TuningResult]:
    """Tunes strength from inline data and answers the result

     Tunes strength from inline data (a subjects/ file's shape) and answers the result;
    nothing is stored.

    Args:
        body (TuningRequest): Tuning input: the shape of a `subjects/subjectNN.json` file
            (subjects/README.md),
            so a study subject file tunes as it is. `id`, `source`, `study`, the study's
            extra anthropometry and each condition's `task`, `level`, `knee_target_deg`,
            `emg` and `source` are accepted and not used.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | TuningResult]
    """

    kwargs = _get_kwargs(
        body=body,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    *,
    client: AuthenticatedClient,
    body: TuningRequest,
) -> Problem | TuningResult | None:
    """Tunes strength from inline data and answers the result

     Tunes strength from inline data (a subjects/ file's shape) and answers the result;
    nothing is stored.

    Args:
        body (TuningRequest): Tuning input: the shape of a `subjects/subjectNN.json` file
            (subjects/README.md),
            so a study subject file tunes as it is. `id`, `source`, `study`, the study's
            extra anthropometry and each condition's `task`, `level`, `knee_target_deg`,
            `emg` and `source` are accepted and not used.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | TuningResult
    """

    return sync_detailed(
        client=client,
        body=body,
    ).parsed


async def asyncio_detailed(
    *,
    client: AuthenticatedClient,
    body: TuningRequest,
) -> Response[Problem | TuningResult]:
    """Tunes strength from inline data and answers the result

     Tunes strength from inline data (a subjects/ file's shape) and answers the result;
    nothing is stored.

    Args:
        body (TuningRequest): Tuning input: the shape of a `subjects/subjectNN.json` file
            (subjects/README.md),
            so a study subject file tunes as it is. `id`, `source`, `study`, the study's
            extra anthropometry and each condition's `task`, `level`, `knee_target_deg`,
            `emg` and `source` are accepted and not used.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | TuningResult]
    """

    kwargs = _get_kwargs(
        body=body,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    *,
    client: AuthenticatedClient,
    body: TuningRequest,
) -> Problem | TuningResult | None:
    """Tunes strength from inline data and answers the result

     Tunes strength from inline data (a subjects/ file's shape) and answers the result;
    nothing is stored.

    Args:
        body (TuningRequest): Tuning input: the shape of a `subjects/subjectNN.json` file
            (subjects/README.md),
            so a study subject file tunes as it is. `id`, `source`, `study`, the study's
            extra anthropometry and each condition's `task`, `level`, `knee_target_deg`,
            `emg` and `source` are accepted and not used.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | TuningResult
    """

    return (
        await asyncio_detailed(
            client=client,
            body=body,
        )
    ).parsed
