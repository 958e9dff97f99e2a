from http import HTTPStatus
from typing import Any
from urllib.parse import quote

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.problem import Problem
from ...models.session import Session
from ...models.session_input import SessionInput
from ...types import UNSET, Response, Unset


def _get_kwargs(
    subject_id: int,
    *,
    body: SessionInput,
    idempotency_key: None | str | Unset = UNSET,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}
    if not isinstance(idempotency_key, Unset):
        headers["Idempotency-Key"] = idempotency_key

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/v1/subjects/{subject_id}/sessions".format(
            subject_id=quote(str(subject_id), safe=""),
        ),
    }

    _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Problem | Session | None:
    if response.status_code == 201:
        response_201 = Session.from_dict(response.json())

        return response_201

    if response.status_code == 400:
        response_400 = Problem.from_dict(response.json())

        return response_400

    if response.status_code == 401:
        response_401 = Problem.from_dict(response.json())

        return response_401

    if response.status_code == 403:
        response_403 = Problem.from_dict(response.json())

        return response_403

    if response.status_code == 404:
        response_404 = Problem.from_dict(response.json())

        return response_404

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


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[Problem | Session]:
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
    body: SessionInput,
    idempotency_key: None | str | Unset = UNSET,
) -> Response[Problem | Session]:
    """Stores a measurement session

     Stores a measurement session (immutable once stored). With an `Idempotency-Key`
    header, a retry with the same key and body answers the stored session again
    (201, header `Idempotent-Replayed: true`) and stores nothing new; the same key with
    a different body is refused with 422.

    Args:
        subject_id (int):
        idempotency_key (None | str | Unset):
        body (SessionInput): A measurement session: MVC forces, trials, EMG per trial, and each
            channel's maximum.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | Session]
    """

    kwargs = _get_kwargs(
        subject_id=subject_id,
        body=body,
        idempotency_key=idempotency_key,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    subject_id: int,
    *,
    client: AuthenticatedClient,
    body: SessionInput,
    idempotency_key: None | str | Unset = UNSET,
) -> Problem | Session | None:
    """Stores a measurement session

     Stores a measurement session (immutable once stored). With an `Idempotency-Key`
    header, a retry with the same key and body answers the stored session again
    (201, header `Idempotent-Replayed: true`) and stores nothing new; the same key with
    a different body is refused with 422.

    Args:
        subject_id (int):
        idempotency_key (None | str | Unset):
        body (SessionInput): A measurement session: MVC forces, trials, EMG per trial, and each
            channel's maximum.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | Session
    """

    return sync_detailed(
        subject_id=subject_id,
        client=client,
        body=body,
        idempotency_key=idempotency_key,
    ).parsed


async def asyncio_detailed(
    subject_id: int,
    *,
    client: AuthenticatedClient,
    body: SessionInput,
    idempotency_key: None | str | Unset = UNSET,
) -> Response[Problem | Session]:
    """Stores a measurement session

     Stores a measurement session (immutable once stored). With an `Idempotency-Key`
    header, a retry with the same key and body answers the stored session again
    (201, header `Idempotent-Replayed: true`) and stores nothing new; the same key with
    a different body is refused with 422.

    Args:
        subject_id (int):
        idempotency_key (None | str | Unset):
        body (SessionInput): A measurement session: MVC forces, trials, EMG per trial, and each
            channel's maximum.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | Session]
    """

    kwargs = _get_kwargs(
        subject_id=subject_id,
        body=body,
        idempotency_key=idempotency_key,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    subject_id: int,
    *,
    client: AuthenticatedClient,
    body: SessionInput,
    idempotency_key: None | str | Unset = UNSET,
) -> Problem | Session | None:
    """Stores a measurement session

     Stores a measurement session (immutable once stored). With an `Idempotency-Key`
    header, a retry with the same key and body answers the stored session again
    (201, header `Idempotent-Replayed: true`) and stores nothing new; the same key with
    a different body is refused with 422.

    Args:
        subject_id (int):
        idempotency_key (None | str | Unset):
        body (SessionInput): A measurement session: MVC forces, trials, EMG per trial, and each
            channel's maximum.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | Session
    """

    return (
        await asyncio_detailed(
            subject_id=subject_id,
            client=client,
            body=body,
            idempotency_key=idempotency_key,
        )
    ).parsed
