from http import HTTPStatus
from typing import Any

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.leg_geometry import LegGeometry
from ...models.leg_geometry_request import LegGeometryRequest
from ...models.problem import Problem
from ...types import Response


def _get_kwargs(
    *,
    body: LegGeometryRequest,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/v1/leg-geometry",
    }

    _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> LegGeometry | Problem | None:
    if response.status_code == 200:
        response_200 = LegGeometry.from_dict(response.json())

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
) -> Response[LegGeometry | Problem]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    *,
    client: AuthenticatedClient,
    body: LegGeometryRequest,
) -> Response[LegGeometry | Problem]:
    """Where the leg's bodies and muscle paths are at a posture

     Where the leg's bodies and muscle paths are at a posture (pelvis frame, m), for drawing it.

    Args:
        body (LegGeometryRequest): A leg at a posture, on the model scaled to the segment lengths
            when given (a
            prediction's `subject.segment_lengths_m` and `model_posture_deg.<side>` draw what it
            solved).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[LegGeometry | Problem]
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
    body: LegGeometryRequest,
) -> LegGeometry | Problem | None:
    """Where the leg's bodies and muscle paths are at a posture

     Where the leg's bodies and muscle paths are at a posture (pelvis frame, m), for drawing it.

    Args:
        body (LegGeometryRequest): A leg at a posture, on the model scaled to the segment lengths
            when given (a
            prediction's `subject.segment_lengths_m` and `model_posture_deg.<side>` draw what it
            solved).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        LegGeometry | Problem
    """

    return sync_detailed(
        client=client,
        body=body,
    ).parsed


async def asyncio_detailed(
    *,
    client: AuthenticatedClient,
    body: LegGeometryRequest,
) -> Response[LegGeometry | Problem]:
    """Where the leg's bodies and muscle paths are at a posture

     Where the leg's bodies and muscle paths are at a posture (pelvis frame, m), for drawing it.

    Args:
        body (LegGeometryRequest): A leg at a posture, on the model scaled to the segment lengths
            when given (a
            prediction's `subject.segment_lengths_m` and `model_posture_deg.<side>` draw what it
            solved).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[LegGeometry | Problem]
    """

    kwargs = _get_kwargs(
        body=body,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    *,
    client: AuthenticatedClient,
    body: LegGeometryRequest,
) -> LegGeometry | Problem | None:
    """Where the leg's bodies and muscle paths are at a posture

     Where the leg's bodies and muscle paths are at a posture (pelvis frame, m), for drawing it.

    Args:
        body (LegGeometryRequest): A leg at a posture, on the model scaled to the segment lengths
            when given (a
            prediction's `subject.segment_lengths_m` and `model_posture_deg.<side>` draw what it
            solved).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        LegGeometry | Problem
    """

    return (
        await asyncio_detailed(
            client=client,
            body=body,
        )
    ).parsed
