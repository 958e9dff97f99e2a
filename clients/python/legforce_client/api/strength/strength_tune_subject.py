from http import HTTPStatus
from typing import Any
from urllib.parse import quote

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.problem import Problem
from ...models.strength_profile import StrengthProfile
from ...types import Response


def _get_kwargs(
    subject_id: int,
) -> dict[str, Any]:

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/v1/subjects/{subject_id}/strength-tuning".format(
            subject_id=quote(str(subject_id), safe=""),
        ),
    }

    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> Problem | StrengthProfile | None:
    if response.status_code == 201:
        response_201 = StrengthProfile.from_dict(response.json())

        return response_201

    if response.status_code == 401:
        response_401 = Problem.from_dict(response.json())

        return response_401

    if response.status_code == 403:
        response_403 = Problem.from_dict(response.json())

        return response_403

    if response.status_code == 404:
        response_404 = Problem.from_dict(response.json())

        return response_404

    if response.status_code == 409:
        response_409 = Problem.from_dict(response.json())

        return response_409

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
) -> Response[Problem | StrengthProfile]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    subject_id: int,
    *,
    client: AuthenticatedClient,
) -> Response[Problem | StrengthProfile]:
    """Tunes a subject's strength into a new profile version

     Tunes the subject's strength from its anthropometry and newest session (the most
    recently stored) and stores the result as a new profile version; earlier versions
    are kept. No request body. 409 when the subject has no session.

    Args:
        subject_id (int):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | StrengthProfile]
    """

    kwargs = _get_kwargs(
        subject_id=subject_id,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    subject_id: int,
    *,
    client: AuthenticatedClient,
) -> Problem | StrengthProfile | None:
    """Tunes a subject's strength into a new profile version

     Tunes the subject's strength from its anthropometry and newest session (the most
    recently stored) and stores the result as a new profile version; earlier versions
    are kept. No request body. 409 when the subject has no session.

    Args:
        subject_id (int):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | StrengthProfile
    """

    return sync_detailed(
        subject_id=subject_id,
        client=client,
    ).parsed


async def asyncio_detailed(
    subject_id: int,
    *,
    client: AuthenticatedClient,
) -> Response[Problem | StrengthProfile]:
    """Tunes a subject's strength into a new profile version

     Tunes the subject's strength from its anthropometry and newest session (the most
    recently stored) and stores the result as a new profile version; earlier versions
    are kept. No request body. 409 when the subject has no session.

    Args:
        subject_id (int):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | StrengthProfile]
    """

    kwargs = _get_kwargs(
        subject_id=subject_id,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    subject_id: int,
    *,
    client: AuthenticatedClient,
) -> Problem | StrengthProfile | None:
    """Tunes a subject's strength into a new profile version

     Tunes the subject's strength from its anthropometry and newest session (the most
    recently stored) and stores the result as a new profile version; earlier versions
    are kept. No request body. 409 when the subject has no session.

    Args:
        subject_id (int):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | StrengthProfile
    """

    return (
        await asyncio_detailed(
            subject_id=subject_id,
            client=client,
        )
    ).parsed
